<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <ForceSuccess>
        <Timeout msec="120000">
          <Repeat num_cycles="-1">
            <Sequence>
              <Navigate goal="lab_entrance"/>
              <Navigate goal="kitchen_entrance"/>
            </Sequence>
          </Repeat>
        </Timeout>
      </ForceSuccess>
      <Navigate goal="nrg_entrance"/>
    </Sequence>
  </BehaviorTree>
</root>
