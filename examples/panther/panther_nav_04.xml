<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <SequenceWithMemory name="three stops in order">
      <Navigate goal="lab_entrance"/>
      <Navigate goal="kitchen_entrance"/>
      <Navigate goal="hallway_east"/>
    </SequenceWithMemory>
  </BehaviorTree>
</root>
