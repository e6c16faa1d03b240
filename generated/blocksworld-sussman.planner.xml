<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <On x="a" y="b" name="on(a, b)"/>
        <On x="b" y="c" name="on(b, c)"/>
      </ReactiveSequence>
      <KeepRunningUntilFailure>
        <ReactiveFallback>
          <ReactiveSequence>
            <Clear x="b" name="clear(b)"/>
            <Holding x="a" name="holding(a)"/>
            <On x="b" y="c" name="on(b, c)"/>
            <ForceSuccess>
              <Stack x="a" y="b" name="stack(a, b)" _skill="stack" _step="6"/>
            </ForceSuccess>
          </ReactiveSequence>
          <ReactiveSequence>
            <Clear x="a" name="clear(a)"/>
            <Clear x="b" name="clear(b)"/>
            <Handempty name="handempty"/>
            <On x="b" y="c" name="on(b, c)"/>
            <Ontable x="a" name="ontable(a)"/>
            <ForceSuccess>
              <PickUp x="a" name="pick-up(a)" _skill="pick-up" _step="5"/>
            </ForceSuccess>
          </ReactiveSequence>
          <ReactiveSequence>
            <Clear x="a" name="clear(a)"/>
            <Clear x="c" name="clear(c)"/>
            <Holding x="b" name="holding(b)"/>
            <Ontable x="a" name="ontable(a)"/>
            <ForceSuccess>
              <Stack x="b" y="c" name="stack(b, c)" _skill="stack" _step="4"/>
            </ForceSuccess>
          </ReactiveSequence>
          <ReactiveSequence>
            <Clear x="a" name="clear(a)"/>
            <Clear x="b" name="clear(b)"/>
            <Clear x="c" name="clear(c)"/>
            <Handempty name="handempty"/>
            <Ontable x="a" name="ontable(a)"/>
            <Ontable x="b" name="ontable(b)"/>
            <ForceSuccess>
              <PickUp x="b" name="pick-up(b)" _skill="pick-up" _step="3"/>
            </ForceSuccess>
          </ReactiveSequence>
          <ReactiveSequence>
            <Clear x="a" name="clear(a)"/>
            <Clear x="b" name="clear(b)"/>
            <Holding x="c" name="holding(c)"/>
            <Ontable x="a" name="ontable(a)"/>
            <Ontable x="b" name="ontable(b)"/>
            <ForceSuccess>
              <PutDown x="c" name="put-down(c)" _skill="put-down" _step="2"/>
            </ForceSuccess>
          </ReactiveSequence>
          <ReactiveSequence>
            <Clear x="b" name="clear(b)"/>
            <Clear x="c" name="clear(c)"/>
            <Handempty name="handempty"/>
            <On x="c" y="a" name="on(c, a)"/>
            <Ontable x="a" name="ontable(a)"/>
            <Ontable x="b" name="ontable(b)"/>
            <ForceSuccess>
              <Unstack x="c" y="a" name="unstack(c, a)" _skill="unstack" _step="1"/>
            </ForceSuccess>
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
