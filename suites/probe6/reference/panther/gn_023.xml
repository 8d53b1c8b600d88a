<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <BackUp distance="1.0"/>
      <MoveForward distance="3.0"/>
      <Spin angle="6.28"/>
    </Sequence>
  </BehaviorTree>
</root>
