<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="vending_machine"/>
      <Navigate goal="lab_entrance"/>
    </Sequence>
  </BehaviorTree>
</root>
