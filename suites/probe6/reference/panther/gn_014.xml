<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <RetryUntilSuccessful num_attempts="3">
        <Fallback>
          <Navigate goal="elevator"/>
          <ForceFailure>
            <BackUp distance="0.5"/>
          </ForceFailure>
        </Fallback>
      </RetryUntilSuccessful>
      <Navigate goal="staircase"/>
    </Fallback>
  </BehaviorTree>
</root>
