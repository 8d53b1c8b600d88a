<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="vending_machine"/>
      <Fallback>
        <Sequence>
          <CheckDetection class="backpack"/>
          <WaitForDetection class="person"/>
          <HeadingController class="person"/>
          <Navigate goal="nrg_entrance"/>
        </Sequence>
        <Sequence>
          <Navigate goal="elevator"/>
          <Navigate goal="nrg_entrance"/>
        </Sequence>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
