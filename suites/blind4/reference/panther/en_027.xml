<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
<Fallback><Sequence><ReactiveFallback><CheckDetection class="chair"/><ForceFailure><Spin angle="6.28"/></ForceFailure></ReactiveFallback><Navigate goal="lab_entrance"/></Sequence><Navigate goal="kitchen_entrance"/></Fallback>
  </BehaviorTree>
</root>
