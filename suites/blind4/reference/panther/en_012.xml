<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
<Sequence><Navigate goal="nrg_entrance"/><Repeat num_cycles="-1"><Sequence><WaitForDetection class="person"/><HeadingController class="person"/></Sequence></Repeat></Sequence>
  </BehaviorTree>
</root>
