<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="lab_entrance"/>
      <ReactiveFallback>
        <CheckDetection class="backpack"/>
        <Spin direction="left" speed="0.3"/>
      </ReactiveFallback>
    </Sequence>
  </BehaviorTree>
</root>
