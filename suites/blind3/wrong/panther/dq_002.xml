<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="hallway_west"/>
      <ReactiveFallback>
        <CheckDetection class="backpack"/>
        <Spin direction="left"/>
      </ReactiveFallback>
      <Navigate goal="lab_entrance"/>
    </Sequence>
  </BehaviorTree>
</root>
