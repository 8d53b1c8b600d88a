<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback name="spin slowly until a person is seen">
      <CheckDetection class="person"/>
      <Spin direction="left" speed="0.3"/>
    </ReactiveFallback>
  </BehaviorTree>
</root>
