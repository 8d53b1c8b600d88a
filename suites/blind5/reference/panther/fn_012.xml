<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <ReactiveFallback>
        <CheckDetection class="person"/>
        <Repeat num_cycles="-1">
          <Sequence>
            <Navigate goal="hallway_west"/>
            <Navigate goal="lab_entrance"/>
          </Sequence>
        </Repeat>
      </ReactiveFallback>
      <HeadingController class="person"/>
      <Navigate goal="nrg_entrance"/>
    </Sequence>
  </BehaviorTree>
</root>
