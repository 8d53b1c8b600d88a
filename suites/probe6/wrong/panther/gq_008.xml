<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="kitchen_entrance"/>
      <WaitForDetection class="person" timeout="10"/>
    </Sequence>
  </BehaviorTree>
</root>
