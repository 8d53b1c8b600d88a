<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <CheckDetection class="person"/>
      <Spin direction="left" speed="0.2"/>
    </ReactiveFallback>
  </BehaviorTree>
</root>
