<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Wait seconds="0" waypoint="{start}"/>
      <Navigate goal="staircase"/>
      <Navigate goal="{start}"/>
    </Sequence>
  </BehaviorTree>
</root>
