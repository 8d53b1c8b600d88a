<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Repeat num_cycles="4">
      <Sequence>
        <Navigate goal="hallway_west"/>
        <Navigate goal="hallway_east"/>
      </Sequence>
    </Repeat>
  </BehaviorTree>
</root>
