<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence name="wait for someone, then go">
      <WaitForDetection class="person" bearing="{person_bearing}"/>
      <Navigate goal="staircase"/>
    </Sequence>
  </BehaviorTree>
</root>
