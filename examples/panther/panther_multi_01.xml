<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback name="reach the elevator or give up">
      <RetryUntilSuccessful name="three tries" num_attempts="3">
        <Fallback>
          <Navigate goal="elevator"/>
          <ForceFailure name="recover, still a failed try">
            <Sequence>
              <BackUp distance="0.5"/>
              <Wait seconds="2"/>
            </Sequence>
          </ForceFailure>
        </Fallback>
      </RetryUntilSuccessful>
      <Navigate name="give up: back to the lab entrance" goal="lab_entrance"/>
    </Fallback>
  </BehaviorTree>
</root>
