<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <Navigate goal="elevator"/>
      <Navigate goal="staircase"/>
    </Fallback>
  </BehaviorTree>
</root>
