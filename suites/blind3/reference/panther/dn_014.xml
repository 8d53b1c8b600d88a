<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <BackUp distance="0.5"/>
      <Spin angle="3.14"/>
      <Navigate goal="staircase"/>
    </Sequence>
  </BehaviorTree>
</root>
