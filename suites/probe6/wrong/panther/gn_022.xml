<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <CheckDetection class="person"/>
      <Navigate goal="kitchen_entrance"/>
    </ReactiveFallback>
  </BehaviorTree>
</root>
