<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Repeat name="greet every visitor" num_cycles="-1">
      <Sequence name="one visitor">
        <Navigate goal="nrg_entrance"/>
        <ReactiveFallback name="pan until someone arrives">
          <CheckDetection class="person"/>
          <Repeat num_cycles="-1">
            <Sequence name="pan back and forth">
              <Spin angle="1.0" speed="0.4"/>
              <Spin angle="-2.0" speed="0.4"/>
              <Spin angle="1.0" speed="0.4"/>
            </Sequence>
          </Repeat>
        </ReactiveFallback>
        <ForceSuccess>
          <Timeout name="greet: face them for 3 s" msec="3000">
            <HeadingController class="person"/>
          </Timeout>
        </ForceSuccess>
        <Navigate goal="lab_entrance"/>
        <Navigate goal="kitchen_entrance"/>
        <Navigate goal="vending_machine"/>
        <Navigate goal="nrg_entrance"/>
      </Sequence>
    </Repeat>
  </BehaviorTree>
</root>
