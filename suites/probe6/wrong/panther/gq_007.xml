<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="staircase"/>
      <MoveForward distance="2.0"/>
    </Sequence>
  </BehaviorTree>
</root>
