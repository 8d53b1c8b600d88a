<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
<Sequence><WaitForDetection class="person"/><MoveForward distance="1.0"/></Sequence>
  </BehaviorTree>
</root>
