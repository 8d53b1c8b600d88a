<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="lab_entrance"/>
      <Spin angle="6.28"/>
      <Navigate goal="kitchen_entrance"/>
      <Spin angle="6.28"/>
      <Navigate goal="vending_machine"/>
      <Spin angle="6.28"/>
      <Navigate goal="nrg_entrance"/>
    </Sequence>
  </BehaviorTree>
</root>
