<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="lab_entrance"/>
      <Fallback>
        <Sequence>
          <CheckDetection class="chair"/>
          <Navigate goal="kitchen_entrance"/>
        </Sequence>
        <Navigate goal="nrg_entrance"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
