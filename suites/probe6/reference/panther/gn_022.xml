<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <ReactiveFallback>
        <CheckDetection class="person"/>
        <Navigate goal="kitchen_entrance"/>
      </ReactiveFallback>
      <ForceSuccess>
        <HeadingController class="person"/>
      </ForceSuccess>
    </Sequence>
  </BehaviorTree>
</root>
