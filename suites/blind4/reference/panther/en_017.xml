<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
<RetryUntilSuccessful num_attempts="2"><Fallback><Navigate goal="lab_entrance"/><ForceFailure><BackUp distance="0.5"/></ForceFailure></Fallback></RetryUntilSuccessful>
  </BehaviorTree>
</root>
