<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <CheckDetection class="person"/>
      <Repeat num_cycles="-1">
        <Sequence>
          <Navigate goal="hallway_west"/>
          <Navigate goal="hallway_east"/>
        </Sequence>
      </Repeat>
    </ReactiveFallback>
  </BehaviorTree>
</root>
