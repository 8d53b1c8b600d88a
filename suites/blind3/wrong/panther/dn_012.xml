<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <MoveForward distance="1.0"/>
      <WaitForDetection class="person"/>
    </Sequence>
  </BehaviorTree>
</root>
