<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="nrg_entrance"/>
      <MoveForward distance="5.0"/>
    </Sequence>
  </BehaviorTree>
</root>
