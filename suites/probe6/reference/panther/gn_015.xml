<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <RetryUntilSuccessful num_attempts="4">
      <Navigate goal="kitchen_entrance"/>
    </RetryUntilSuccessful>
  </BehaviorTree>
</root>
