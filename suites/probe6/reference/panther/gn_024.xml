<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <Timeout msec="20000">
        <ReactiveFallback>
          <CheckDetection class="person"/>
          <Spin direction="left" speed="0.5"/>
        </ReactiveFallback>
      </Timeout>
      <Navigate goal="kitchen_entrance"/>
    </Fallback>
  </BehaviorTree>
</root>
