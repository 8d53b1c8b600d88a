<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
<Repeat num_cycles="3"><Sequence><Navigate goal="vending_machine"/><Wait seconds="5"/><Navigate goal="nrg_entrance"/></Sequence></Repeat>
  </BehaviorTree>
</root>
