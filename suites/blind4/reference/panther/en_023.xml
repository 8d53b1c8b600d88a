<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
<Sequence><Navigate goal="vending_machine"/><ForceSuccess><Sequence><WaitForDetection class="person" timeout="5"/><HeadingController class="person"/></Sequence></ForceSuccess><Navigate goal="nrg_entrance"/></Sequence>
  </BehaviorTree>
</root>
