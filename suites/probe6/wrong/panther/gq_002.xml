<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="lab_entrance"/>
      <MoveForward distance="1.0"/>
    </Sequence>
  </BehaviorTree>
</root>
