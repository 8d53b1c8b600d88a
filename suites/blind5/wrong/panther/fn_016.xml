<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="vending_machine"/>
      <CheckDetection class="backpack"/>
      <WaitForDetection class="person" timeout="60"/>
      <Navigate goal="elevator"/>
      <Navigate goal="nrg_entrance"/>
    </Sequence>
  </BehaviorTree>
</root>
