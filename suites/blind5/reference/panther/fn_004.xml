<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="lab_entrance"/>
      <Fallback>
        <WaitForDetection class="person" timeout="20"/>
        <Sequence>
          <Navigate goal="kitchen_entrance"/>
          <Navigate goal="nrg_entrance"/>
        </Sequence>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
