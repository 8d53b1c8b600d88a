<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
<Sequence><Navigate goal="lab_entrance"/><Fallback><Sequence><WaitForDetection class="backpack"/><Navigate goal="nrg_entrance"/></Sequence><Navigate goal="elevator"/></Fallback></Sequence>
  </BehaviorTree>
</root>
