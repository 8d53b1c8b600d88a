<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Repeat num_cycles="3">
        <Sequence>
          <Navigate goal="lab_entrance"/>
          <Navigate goal="vending_machine"/>
        </Sequence>
      </Repeat>
      <Navigate goal="elevator"/>
    </Sequence>
  </BehaviorTree>
</root>
