<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ForceSuccess>
      <Timeout msec="60000">
        <Repeat num_cycles="-1">
          <Sequence>
            <WaitForDetection class="person"/>
            <HeadingController class="person"/>
          </Sequence>
        </Repeat>
      </Timeout>
    </ForceSuccess>
  </BehaviorTree>
</root>
