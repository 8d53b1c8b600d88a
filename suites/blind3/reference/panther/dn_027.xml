<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="staircase"/>
      <Navigate goal="hallway_west"/>
      <Navigate goal="nrg_entrance"/>
      <Navigate goal="kitchen_entrance"/>
      <Navigate goal="hallway_east"/>
      <Navigate goal="elevator"/>
    </Sequence>
  </BehaviorTree>
</root>
