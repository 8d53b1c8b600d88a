<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <ReactiveFallback>
        <CheckDetection class="backpack"/>
        <Spin direction="left" speed="0.3"/>
      </ReactiveFallback>
      <Navigate goal="nrg_entrance"/>
    </Sequence>
  </BehaviorTree>
</root>
