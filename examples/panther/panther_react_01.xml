<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence name="sweep, then face the visitor">
      <ReactiveFallback name="sweep until someone is seen">
        <CheckDetection class="person"/>
        <Repeat name="sweep periodically" num_cycles="-1">
          <Sequence>
            <Spin name="look all around" angle="6.28" speed="0.6"/>
            <Wait seconds="2"/>
          </Sequence>
        </Repeat>
      </ReactiveFallback>
      <HeadingController name="face them until they leave" class="person"/>
    </Sequence>
  </BehaviorTree>
</root>
