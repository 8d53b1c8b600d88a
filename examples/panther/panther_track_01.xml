<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Repeat name="every visitor" num_cycles="-1">
      <Sequence name="wait, then face">
        <WaitForDetection class="person"/>
        <HeadingController class="person"/>
      </Sequence>
    </Repeat>
  </BehaviorTree>
</root>
