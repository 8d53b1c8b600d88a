<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="elevator"/>
      <Wait seconds="30"/>
    </Sequence>
  </BehaviorTree>
</root>
