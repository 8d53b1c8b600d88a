<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <WaitForDetection class="person"/>
      <HeadingController class="person"/>
      <Wait seconds="50"/>
    </Sequence>
  </BehaviorTree>
</root>
