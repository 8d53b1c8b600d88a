<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
<Sequence><ReactiveFallback><CheckDetection class="backpack"/><Spin direction="right" speed="0.5"/></ReactiveFallback><Navigate goal="staircase"/></Sequence>
  </BehaviorTree>
</root>
