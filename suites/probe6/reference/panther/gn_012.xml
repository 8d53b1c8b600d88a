<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <RetryUntilSuccessful num_attempts="-1">
      <Fallback>
        <ReactiveSequence>
          <Inverter>
            <CheckDetection class="person"/>
          </Inverter>
          <Navigate goal="lab_entrance"/>
        </ReactiveSequence>
        <ForceFailure>
          <Sequence>
            <BackUp distance="0.3"/>
            <KeepRunningUntilFailure>
              <CheckDetection class="person"/>
            </KeepRunningUntilFailure>
          </Sequence>
        </ForceFailure>
      </Fallback>
    </RetryUntilSuccessful>
  </BehaviorTree>
</root>
