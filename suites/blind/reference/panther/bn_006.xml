<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="lab_entrance"/>
      <Repeat num_cycles="2">
        <Sequence>
          <Navigate goal="hallway_east"/>
          <Navigate goal="lab_entrance"/>
        </Sequence>
      </Repeat>
    </Sequence>
  </BehaviorTree>
</root>
