<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Navigate goal="kitchen_entrance"/>
      <Wait seconds="20"/>
      <Navigate goal="lab_entrance"/>
    </Sequence>
  </BehaviorTree>
</root>
