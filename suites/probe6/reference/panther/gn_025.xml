<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <Sequence>
        <Timeout msec="20000">
          <ReactiveFallback>
            <CheckDetection class="person"/>
            <Spin direction="left" speed="0.5"/>
          </ReactiveFallback>
        </Timeout>
        <HeadingController class="person"/>
      </Sequence>
      <Navigate goal="kitchen_entrance"/>
    </Fallback>
  </BehaviorTree>
</root>
