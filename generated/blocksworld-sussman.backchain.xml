<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback name="reach on(a, b), on(b, c)" _method="regression">
      <ReactiveSequence name="goal holds">
        <On x="a" y="b" name="on(a, b)"/>
        <On x="b" y="c" name="on(b, c)"/>
      </ReactiveSequence>
      <KeepRunningUntilFailure name="keep stepping until the goal">
        <ReactiveFallback name="a step towards the goal">
          <ReactiveSequence name="stack(a, b) when clear(b), holding(a), on(b, c)" _leads_to="on(a, b), on(b, c)">
            <Clear x="b" name="clear(b)"/>
            <Holding x="a" name="holding(a)"/>
            <On x="b" y="c" name="on(b, c)"/>
            <Stack x="a" y="b" name="stack(a, b)" _skill="stack"/>
          </ReactiveSequence>
          <ReactiveSequence name="pick-up(a) when clear(a), clear(b), handempty, on(b, c), ontable(a)" _leads_to="clear(b), holding(a), on(b, c)">
            <Clear x="a" name="clear(a)"/>
            <Clear x="b" name="clear(b)"/>
            <Handempty name="handempty"/>
            <On x="b" y="c" name="on(b, c)"/>
            <Ontable x="a" name="ontable(a)"/>
            <PickUp x="a" name="pick-up(a)" _skill="pick-up"/>
          </ReactiveSequence>
          <ReactiveSequence name="stack(b, c) when clear(a), clear(c), holding(b), ontable(a)" _leads_to="clear(a), clear(b), handempty, on(b, c), ontable(a)">
            <Clear x="a" name="clear(a)"/>
            <Clear x="c" name="clear(c)"/>
            <Holding x="b" name="holding(b)"/>
            <Ontable x="a" name="ontable(a)"/>
            <Stack x="b" y="c" name="stack(b, c)" _skill="stack"/>
          </ReactiveSequence>
          <ReactiveSequence name="pick-up(b) when clear(a), clear(b), clear(c), handempty, ontable(a), ontable(b)" _leads_to="clear(a), clear(c), holding(b), ontable(a)">
            <Clear x="a" name="clear(a)"/>
            <Clear x="b" name="clear(b)"/>
            <Clear x="c" name="clear(c)"/>
            <Handempty name="handempty"/>
            <Ontable x="a" name="ontable(a)"/>
            <Ontable x="b" name="ontable(b)"/>
            <PickUp x="b" name="pick-up(b)" _skill="pick-up"/>
          </ReactiveSequence>
          <ReactiveSequence name="put-down(c) when clear(a), clear(b), holding(c), ontable(a), ontable(b)" _leads_to="clear(a), clear(b), clear(c), handempty, ontable(a), ontable(b)">
            <Clear x="a" name="clear(a)"/>
            <Clear x="b" name="clear(b)"/>
            <Holding x="c" name="holding(c)"/>
            <Ontable x="a" name="ontable(a)"/>
            <Ontable x="b" name="ontable(b)"/>
            <PutDown x="c" name="put-down(c)" _skill="put-down"/>
          </ReactiveSequence>
          <ReactiveSequence name="unstack(c, a) when clear(b), clear(c), handempty, on(c, a), ontable(a), ontable(b)" _leads_to="clear(a), clear(b), holding(c), ontable(a), ontable(b)">
            <Clear x="b" name="clear(b)"/>
            <Clear x="c" name="clear(c)"/>
            <Handempty name="handempty"/>
            <On x="c" y="a" name="on(c, a)"/>
            <Ontable x="a" name="ontable(a)"/>
            <Ontable x="b" name="ontable(b)"/>
            <Unstack x="c" y="a" name="unstack(c, a)" _skill="unstack"/>
          </ReactiveSequence>
        </ReactiveFallback>
      </KeepRunningUntilFailure>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="Clear">
      <input_port name="x" type="std::string"/>
    </Condition>
    <Condition ID="Handempty"/>
    <Condition ID="Holding">
      <input_port name="x" type="std::string"/>
    </Condition>
    <Condition ID="On">
      <input_port name="x" type="std::string"/>
      <input_port name="y" type="std::string"/>
    </Condition>
    <Condition ID="Ontable">
      <input_port name="x" type="std::string"/>
    </Condition>
    <Action ID="PickUp">
      <input_port name="x" type="std::string"/>
    </Action>
    <Action ID="PutDown">
      <input_port name="x" type="std::string"/>
    </Action>
    <Action ID="Stack">
      <input_port name="x" type="std::string"/>
      <input_port name="y" type="std::string"/>
    </Action>
    <Action ID="Unstack">
      <input_port name="x" type="std::string"/>
      <input_port name="y" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
