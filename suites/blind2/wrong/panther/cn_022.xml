<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <Navigate goal="staircase"/>
      <Navigate goal="hallway_west"/>
    </Fallback>
  </BehaviorTree>
</root>
