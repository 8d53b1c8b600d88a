<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="lab_entrance"/>
      <RetryUntilSuccessful num_attempts="2">
        <Navigate goal="elevator"/>
      </RetryUntilSuccessful>
      <Navigate goal="kitchen_entrance"/>
    </Sequence>
  </BehaviorTree>
</root>
