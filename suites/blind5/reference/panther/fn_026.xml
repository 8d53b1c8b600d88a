<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Repeat num_cycles="2">
        <SequenceWithMemory>
          <RetryUntilSuccessful num_attempts="-1">
            <Fallback>
              <ReactiveSequence>
                <Inverter>
                  <CheckDetection class="person"/>
                </Inverter>
                <Navigate goal="kitchen_entrance"/>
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
                <Navigate goal="elevator"/>
              </ReactiveSequence>
              <ForceFailure>
                <HeadingController class="person"/>
              </ForceFailure>
            </Fallback>
          </RetryUntilSuccessful>
        </SequenceWithMemory>
      </Repeat>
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
    </Sequence>
  </BehaviorTree>
</root>
