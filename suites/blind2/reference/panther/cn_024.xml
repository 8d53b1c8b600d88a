<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <BackUp distance="1.0"/>
      <Spin angle="3.14"/>
      <Navigate goal="staircase"/>
    </Sequence>
  </BehaviorTree>
</root>
