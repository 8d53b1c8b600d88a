<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <CheckDetection class="backpack"/>
      <Spin direction="left" speed="0.3"/>
    </ReactiveFallback>
  </BehaviorTree>
</root>
