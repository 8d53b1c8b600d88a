<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <WaitForDetection class="person"/>
      <Navigate goal="lab_entrance"/>
    </Sequence>
  </BehaviorTree>
</root>
