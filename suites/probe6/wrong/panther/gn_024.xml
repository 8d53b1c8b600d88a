<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <ReactiveFallback>
        <CheckDetection class="person"/>
        <Spin direction="left" speed="0.5"/>
      </ReactiveFallback>
      <Navigate goal="kitchen_entrance"/>
    </Sequence>
  </BehaviorTree>
</root>
