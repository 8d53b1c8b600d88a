<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <ReactiveFallback>
        <CheckDetection class="person"/>
        <Repeat num_cycles="-1">
          <Sequence>
            <Navigate goal="kitchen_entrance"/>
            <Navigate goal="hallway_east"/>
          </Sequence>
        </Repeat>
      </ReactiveFallback>
      <Navigate goal="nrg_entrance"/>
    </Sequence>
  </BehaviorTree>
</root>
