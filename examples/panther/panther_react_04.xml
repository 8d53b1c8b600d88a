<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence name="patrol, then face the person">
      <ReactiveFallback name="patrol until someone is seen">
        <CheckDetection class="person"/>
        <Repeat num_cycles="-1">
          <Sequence name="one round">
            <Navigate goal="lab_entrance"/>
            <Navigate goal="hallway_east"/>
          </Sequence>
        </Repeat>
      </ReactiveFallback>
      <HeadingController class="person"/>
    </Sequence>
  </BehaviorTree>
</root>
