<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Repeat num_cycles="3">
      <Sequence>
        <Navigate goal="lab_entrance"/>
        <Navigate goal="vending_machine"/>
      </Sequence>
    </Repeat>
  </BehaviorTree>
</root>
