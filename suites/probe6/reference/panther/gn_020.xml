<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Repeat num_cycles="2">
      <SequenceWithMemory>
        <RetryUntilSuccessful num_attempts="-1">
          <Fallback>
            <ReactiveSequence>
              <Inverter>
                <CheckDetection class="person"/>
              </Inverter>
              <Navigate goal="lab_entrance"/>
            </ReactiveSequence>
            <ForceFailure>
              <HeadingController class="person"/>
            </ForceFailure>
          </Fallback>
        </RetryUntilSuccessful>
        <RetryUntilSuccessful num_attempts="-1">
          <Fallback>
            <ReactiveSequence>
              <Inverter>
                <CheckDetection class="person"/>
              </Inverter>
              <Navigate goal="vending_machine"/>
            </ReactiveSequence>
            <ForceFailure>
              <HeadingController class="person"/>
            </ForceFailure>
          </Fallback>
        </RetryUntilSuccessful>
        <RetryUntilSuccessful num_attempts="-1">
          <Fallback>
            <ReactiveSequence>
              <Inverter>
                <CheckDetection class="person"/>
              </Inverter>
              <Navigate goal="nrg_entrance"/>
            </ReactiveSequence>
            <ForceFailure>
              <HeadingController class="person"/>
            </ForceFailure>
          </Fallback>
        </RetryUntilSuccessful>
      </SequenceWithMemory>
    </Repeat>
  </BehaviorTree>
</root>
