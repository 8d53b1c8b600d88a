<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="lab_entrance"/>
      <Fallback>
        <Sequence>
          <WaitForDetection class="person" timeout="30"/>
          <Navigate goal="kitchen_entrance"/>
        </Sequence>
        <Navigate goal="nrg_entrance"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
