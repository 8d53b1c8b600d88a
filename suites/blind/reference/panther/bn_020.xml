<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <ReactiveFallback>
        <CheckDetection class="person"/>
        <Navigate goal="kitchen_entrance"/>
      </ReactiveFallback>
      <HeadingController class="person"/>
    </Sequence>
  </BehaviorTree>
</root>
