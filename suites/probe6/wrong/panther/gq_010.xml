<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <WaitForDetection class="person" timeout="20"/>
      <HeadingController class="person"/>
    </Sequence>
  </BehaviorTree>
</root>
