<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <RetryUntilSuccessful num_attempts="2">
        <Navigate goal="staircase"/>
      </RetryUntilSuccessful>
      <Navigate goal="hallway_west"/>
    </Fallback>
  </BehaviorTree>
</root>
