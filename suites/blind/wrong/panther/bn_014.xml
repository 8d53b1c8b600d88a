<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <WaitForDetection class="person" timeout="50"/>
      <Navigate goal="staircase"/>
    </Fallback>
  </BehaviorTree>
</root>
