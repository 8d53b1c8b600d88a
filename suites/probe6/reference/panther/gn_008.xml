<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="elevator"/>
      <Fallback>
        <Sequence>
          <WaitForDetection class="person" timeout="30"/>
          <HeadingController class="person"/>
          <Navigate goal="nrg_entrance"/>
        </Sequence>
        <Navigate goal="staircase"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
