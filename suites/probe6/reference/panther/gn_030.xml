<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <WaitForDetection class="person"/>
      <ForceSuccess>
        <Timeout msec="3000">
          <HeadingController class="person"/>
        </Timeout>
      </ForceSuccess>
      <Navigate goal="kitchen_entrance"/>
      <Navigate goal="vending_machine"/>
      <Navigate goal="nrg_entrance"/>
    </Sequence>
  </BehaviorTree>
</root>
