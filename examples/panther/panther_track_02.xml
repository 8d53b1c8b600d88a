<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence name="greet and approach">
      <WaitForDetection class="person"/>
      <ForceSuccess>
        <Timeout name="face them for 3 s" msec="3000">
          <HeadingController class="person"/>
        </Timeout>
      </ForceSuccess>
      <MoveForward distance="1.0"/>
    </Sequence>
  </BehaviorTree>
</root>
