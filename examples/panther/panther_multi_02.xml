<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Repeat name="two rounds of the hallway" num_cycles="2">
      <SequenceWithMemory name="one round">
          <RetryUntilSuccessful name="reach hallway_west, pausing for people" num_attempts="-1">
            <Fallback>
              <ReactiveSequence>
                <Inverter>
                  <CheckDetection class="person"/>
                </Inverter>
                <Navigate goal="hallway_west"/>
              </ReactiveSequence>
              <ForceFailure name="face them until they leave">
                <HeadingController class="person"/>
              </ForceFailure>
            </Fallback>
          </RetryUntilSuccessful>
          <RetryUntilSuccessful name="reach hallway_east, pausing for people" num_attempts="-1">
            <Fallback>
              <ReactiveSequence>
                <Inverter>
                  <CheckDetection class="person"/>
                </Inverter>
                <Navigate goal="hallway_east"/>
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
