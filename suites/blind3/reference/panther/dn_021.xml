<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <RetryUntilSuccessful num_attempts="3">
        <Fallback>
          <Navigate goal="elevator"/>
          <ForceFailure>
            <Sequence>
              <BackUp distance="0.5"/>
              <Wait seconds="2"/>
            </Sequence>
          </ForceFailure>
        </Fallback>
      </RetryUntilSuccessful>
      <Navigate goal="hallway_east"/>
    </Fallback>
  </BehaviorTree>
</root>
