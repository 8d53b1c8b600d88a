<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <Timeout msec="15000">
        <Navigate goal="elevator"/>
      </Timeout>
      <Navigate goal="hallway_east"/>
    </Fallback>
  </BehaviorTree>
</root>
