<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <ForceSuccess>
        <Timeout msec="90000">
          <Repeat num_cycles="-1">
            <Sequence>
              <WaitForDetection class="person"/>
              <HeadingController class="person"/>
            </Sequence>
          </Repeat>
        </Timeout>
      </ForceSuccess>
      <Navigate goal="lab_entrance"/>
    </Sequence>
  </BehaviorTree>
</root>
