<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
<Fallback><Sequence><WaitForDetection class="person" timeout="20"/><HeadingController class="person"/></Sequence><Navigate goal="lab_entrance"/></Fallback>
  </BehaviorTree>
</root>
