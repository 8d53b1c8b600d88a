<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Repeat num_cycles="2">
      <SequenceWithMemory>
        <Navigate goal="kitchen_entrance"/>
        <Navigate goal="elevator"/>
      </SequenceWithMemory>
    </Repeat>
  </BehaviorTree>
</root>
