<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="lab_entrance"/>
      <Fallback>
        <Sequence>
          <CheckDetection class="chair"/>
          <Navigate goal="kitchen_entrance"/>
        </Sequence>
        <Navigate goal="vending_machine"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
