<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <RetryUntilSuccessful name="resume after each stop" num_attempts="20">
      <Fallback>
        <ReactiveSequence name="drive while the way is clear">
          <Inverter>
            <CheckDetection class="person"/>
          </Inverter>
          <Navigate goal="vending_machine"/>
        </ReactiveSequence>
        <ForceFailure name="someone is there: wait, then try again">
          <Wait seconds="2"/>
        </ForceFailure>
      </Fallback>
    </RetryUntilSuccessful>
  </BehaviorTree>
</root>
