<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <RetryUntilSuccessful num_attempts="5">
        <Fallback>
          <Navigate goal="elevator"/>
          <ForceFailure>
            <Sequence>
              <BackUp distance="0.3"/>
              <Wait seconds="1"/>
            </Sequence>
          </ForceFailure>
        </Fallback>
      </RetryUntilSuccessful>
      <Navigate goal="vending_machine"/>
    </Fallback>
  </BehaviorTree>
</root>
