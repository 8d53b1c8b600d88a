<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="staircase"/>
      <Spin angle="6.28"/>
      <Navigate goal="hallway_west"/>
      <Spin angle="6.28"/>
      <Navigate goal="nrg_entrance"/>
    </Sequence>
  </BehaviorTree>
</root>
