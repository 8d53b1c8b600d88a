<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="vending_machine"/>
      <Fallback>
        <WaitForDetection class="person" timeout="15"/>
        <Sequence>
          <Navigate goal="kitchen_entrance"/>
          <Fallback>
            <WaitForDetection class="person" timeout="15"/>
            <Navigate goal="nrg_entrance"/>
          </Fallback>
        </Sequence>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
