<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <RetryUntilSuccessful num_attempts="-1">
      <Fallback>
        <ReactiveSequence>
          <Inverter>
            <CheckDetection class="person"/>
          </Inverter>
          <Navigate goal="vending_machine"/>
        </ReactiveSequence>
        <ForceFailure>
          <Wait seconds="1"/>
        </ForceFailure>
      </Fallback>
    </RetryUntilSuccessful>
  </BehaviorTree>
</root>
