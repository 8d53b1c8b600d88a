<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Repeat name="patrol forever" num_cycles="-1">
      <SequenceWithMemory name="one round">
          <RetryUntilSuccessful name="reach kitchen_entrance, pausing for people" num_attempts="-1">
            <Fallback>
              <ReactiveSequence>
                <Inverter>
                  <CheckDetection class="person"/>
                </Inverter>
                <Navigate goal="kitchen_entrance"/>
              </ReactiveSequence>
              <ForceFailure name="face them until they leave">
                <HeadingController class="person"/>
              </ForceFailure>
            </Fallback>
          </RetryUntilSuccessful>
          <RetryUntilSuccessful name="reach elevator, pausing for people" num_attempts="-1">
            <Fallback>
              <ReactiveSequence>
                <Inverter>
                  <CheckDetection class="person"/>
                </Inverter>
                <Navigate goal="elevator"/>
              </ReactiveSequence>
              <ForceFailure name="face them until they leave">
                <HeadingController class="person"/>
              </ForceFailure>
            </Fallback>
          </RetryUntilSuccessful>
      </SequenceWithMemory>
    </Repeat>
  </BehaviorTree>
</root>
