<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
<RetryUntilSuccessful num_attempts="40"><Fallback><ReactiveSequence><Inverter><CheckDetection class="person"/></Inverter><Navigate goal="hallway_east"/></ReactiveSequence><ForceFailure><Wait seconds="2"/></ForceFailure></Fallback></RetryUntilSuccessful>
  </BehaviorTree>
</root>
