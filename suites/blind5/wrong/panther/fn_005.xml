<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="lab_entrance"/>
      <Fallback>
        <Sequence>
          <WaitForDetection class="person" timeout="30"/>
          <Navigate goal="nrg_entrance"/>
        </Sequence>
        <Navigate goal="vending_machine"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
