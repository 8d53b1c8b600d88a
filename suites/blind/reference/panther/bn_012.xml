<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="lab_entrance"/>
      <Fallback>
        <Sequence>
          <WaitForDetection class="person" timeout="60"/>
          <HeadingController class="person"/>
        </Sequence>
        <Navigate goal="nrg_entrance"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
