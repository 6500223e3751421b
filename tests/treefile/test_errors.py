"""Broken tree files: every problem is reported, each at the right line with a useful message."""

from __future__ import annotations

import pytest

from bt_disasm.treefile import Diagnostic, TreeFileError, build_tree, load_tree, parse_tree_file, validate

ROBOTS = ["r1", "r2"]


def errors_of(path, registry, robots=ROBOTS) -> list[Diagnostic]:
    """All diagnostics for a file, whether reading already failed or validation finds them."""
    try:
        doc = parse_tree_file(path, robots)
    except TreeFileError as e:
        return e.errors
    return validate(doc, registry)


def only_error(path, registry, robots=ROBOTS) -> Diagnostic:
    errors = errors_of(path, registry, robots)
    assert len(errors) == 1, "\n".join(map(str, errors))
    return errors[0]


# (file body, marker on the offending line, message fragment, hint fragment)
SINGLE_ERRORS = [
    pytest.param(
        """
        trees:
          Main:
            Sequence:
              children:
                - Writter: {value: a, out: "{x}"}
        """,
        "Writter", "unknown node type 'Writter'", "did you mean 'Writer'?", id="unknown-node-did-you-mean",
    ),
    pytest.param(
        """
        trees:
          Main:
            Sequence:
              children:
                - Fail
                - sequence: {children: [Fail]}
                - Reader: {name: r}
        """,
        "Reader", "required input port 'inp' of 'Reader' is not set", "inp:", id="missing-required-port",
    ),
    pytest.param(
        """
        trees:
          Main:
            Sequence:
              children:
                - Fail
                - Inverter:
                    children:
                      - Fail
                      - Fail
        """,
        "Inverter", "decorator 'Inverter' must have exactly one child, found 2", "Sequence",
        id="decorator-two-children",
    ),
    pytest.param(
        """
        main_tree_to_execute: Main
        trees:
          Main:
            Sequence:
              children:
                - SubTree: {ID: Wroker, name: w}
          Worker:
            Fail
        """,
        "Wroker", "unknown SubTree ID 'Wroker'", "did you mean 'Worker'?", id="unknown-subtree-id",
    ),
    pytest.param(
        """
        trees:
          Main:
            Sequence:
              children:
                - Fail
                - Writer: {value: a, out: "{x}"]
                - Fail
        """,
        "Writer", "YAML syntax error", "", id="bad-yaml-syntax",
    ),
    pytest.param(
        """
        trees:
          Main:
            Sequence:
              children:
                - Fail:
                  name: oops
        """,
        "- Fail:", "a node must have exactly one key (its type), found 2", "indent the attributes",
        id="node-with-two-keys",
    ),
    pytest.param(
        """
        trees:
          Main:
            Writer:
              value: a
              out: "{x}"
              colour: red
        """,
        "colour", "'Writer' has no port or argument 'colour'", "value, out", id="attribute-not-a-port",
    ),
    pytest.param(
        """
        trees:
          Main:
            Writer: {value: a,
                     out: x}
        """,
        "out: x", "output port 'out' of 'Writer' must be bound to a blackboard key", '"{out}"',
        id="output-port-not-a-key",
    ),
    pytest.param(
        """
        trees:
          Main:
            Measure:
              count: many
              total: "{t}"
        """,
        "many", "input port 'count' of 'Measure': 'many' is not a valid int", "", id="literal-of-wrong-type",
    ),
    pytest.param(
        """
        trees:
          Main:
            Sequence: {memory: true}
        """,
        "Sequence", "composite 'Sequence' has no children", "children", id="composite-without-children",
    ),
    pytest.param(
        """
        trees:
          Main:
            Fail:
              child: Fail
        """,
        "Fail:", "leaf 'Fail' cannot have children", "", id="leaf-with-children",
    ),
    pytest.param(
        """
        main_tree_to_execute: Mian
        trees:
          Main:
            Fail
        """,
        "Mian", "main tree 'Mian' is not defined", "did you mean 'Main'?", id="unknown-main-tree",
    ),
    pytest.param(
        """
        trees:
          Main:
            Fail
          Other:
            Fail
        """,
        "trees:", "no main tree", "main_tree_to_execute", id="ambiguous-main-tree",
    ),
    pytest.param(
        """
        trees:
          Main:
            Sequence:
              children:
                - Writer: {value: a, out: "{/shared}"}
        """,
        "/shared", "root blackboard key '{/shared}' is not supported", "pass it down", id="root-key",
    ),
    pytest.param(
        """
        main_tree_to_execute: Main
        trees:
          Main:
            Sequence:
              children:
                - SubTree: {ID: Loop, name: l}
          Loop:
            Sequence:
              children:
                - SubTree: {ID: Main, name: m}
        """,
        "ID: Main", "SubTree recursion: Main -> Loop -> Main", "", id="subtree-recursion",
    ),
    pytest.param(
        """
        trees:
          Main:
            Sequence:
              name: s
              children:
                - Fail: {name: f}
                - Fail: {name: f}  # again
        """,
        "again", "duplicate node name 's.f'", "line", id="duplicate-node-name",
    ),
    pytest.param(
        """
        main_tree_to_execute: Main
        trees:
          Main:
            Sequence:
              children:
                - SubTree: {ID: W, name: w}
                - SubTree: {ID: W, name: w}  # again
          W:
            Fail
        """,
        "again", "two SubTrees use the blackboard namespace '/w'", "different names",
        id="same-namespace-twice",
    ),
    pytest.param(
        """
        main_tree_to_execute: Main
        trees:
          Main:
            Sequence:
              children:
                - SubTree: {ID: W, name: w, robto: r1}
          W:
            _ports: {robot: ""}
            Reader: {inp: "{robot}"}
        """,
        "robto", "SubTree attribute 'robto' is not a port of tree 'W'", "did you mean 'robot'?",
        id="subtree-remap-typo",
    ),
    pytest.param(
        """
        trees:
          Main:
            Retry:
              num_failures: "{n}"
              child: Fail
        """,
        "num_failures", "argument 'num_failures' of 'Retry' is the key '{n}'", "_ports",
        id="decorator-argument-not-constant",
    ),
    pytest.param(
        """
        trees:
          Main:
            Parallel:
              policy: success_on_al
              children: [Fail]
        """,
        "policy", "Parallel policy must be one of", "'success_on_all'", id="parallel-policy",
    ),
    pytest.param(
        """
        trees:
          Main:
            Writer: {value: a, out: "{x}"}
        tres: {}
        """,
        "tres", "unknown top-level key 'tres'", "did you mean 'trees'?", id="unknown-top-level-key",
    ),
    pytest.param(
        """
        trees:
          Main:
            Writer:
              value: a
              value: b
              out: "{x}"
        """,
        "value: b", "duplicate key 'value'", "line", id="duplicate-yaml-key",
    ),
]


@pytest.mark.parametrize(("body", "marker", "message", "hint"), SINGLE_ERRORS)
def test_single_error_has_line_message_and_hint(write, registry, line_of, body, marker, message, hint):
    path = write("tree.yaml", body)
    error = only_error(path, registry)
    assert error.file == str(path)
    assert error.line == line_of(path, marker)
    assert message in error.message
    assert hint in error.hint
    assert str(error).startswith(f"{path}:{error.line}:{error.col}: error: ")


def test_columns_point_at_the_attribute(write, registry):
    path = write("tree.yaml", """
        trees:
          Main:
            Writer: {value: a, out: "{x}", colour: red}
        """)
    error = only_error(path, registry)
    assert (error.line, error.col) == (3, 36)


def test_all_errors_are_reported_at_once(write, registry, line_of):
    path = write("tree.yaml", """
        trees:
          Main:
            Sequence:
              children:
                - Writter: {value: a, out: "{x}"}
                - Reader
                - Inverter: {children: [Fail, Fail]}
                - SubTree: {ID: Nope}
                - Fail:
                  name: oops
        """)
    errors = errors_of(path, registry)
    lines = {e.line for e in errors}
    for marker in ("Writter", "Reader", "Inverter", "Nope", "- Fail:"):
        assert line_of(path, marker) in lines, marker
    with pytest.raises(TreeFileError) as caught:
        build_tree(parse_tree_file(path, ROBOTS), registry)
    assert caught.value.errors == errors
    assert str(caught.value).startswith(f"{len(errors)} errors in tree file\n")


def test_yaml_syntax_error_raises_from_parse_with_its_line(write, line_of):
    path = write("tree.yaml", """
        trees:
          Main:
            Sequence: {children: [Fail, Fail}
        """)
    with pytest.raises(TreeFileError) as caught:
        parse_tree_file(path, ROBOTS)
    (error,) = caught.value.errors
    assert error.line == line_of(path, "Sequence")
    assert "YAML syntax error" in error.message


def test_per_robot_needs_robots(write, registry):
    path = write("tree.yaml", """
        main_tree_to_execute: Main
        trees:
          Main:
            Parallel: {children: [{PerRobot: {ID: W}}]}
          W:
            Fail
        """)
    error = only_error(path, registry, robots=[])
    assert "PerRobot needs the robot list" in error.message
    assert error.line == 4


def test_per_robot_rejects_robot_names_that_break_namespaces(write, registry):
    path = write("tree.yaml", """
        main_tree_to_execute: Main
        trees:
          Main:
            Parallel: {children: [{PerRobot: {ID: W}}]}
          W:
            Fail
        """)
    error = only_error(path, registry, robots=["ur10.left"])
    assert "cannot name a subtree" in error.message


def test_include_cycle_is_reported_at_the_include(write, registry, line_of):
    write("b.yaml", """
        include: [a.yaml]
        trees:
          B:
            Fail
        """)
    a = write("a.yaml", """
        include:
          - b.yaml
        trees:
          A:
            Fail
        """)
    error = only_error(a, registry)
    assert error.file.endswith("b.yaml")
    assert error.line == 1
    assert "include cycle" in error.message and "a.yaml -> " in error.message


def test_errors_in_included_files_point_into_them(write, registry, line_of):
    lib = write("lib.yaml", """
        trees:
          Lib:
            Sequence:
              children:
                - Readr: {inp: "{x}"}
        """)
    main = write("main.yaml", """
        include: [lib.yaml]
        trees:
          Main:
            SubTree: {ID: Lib, name: lib}
        """)
    error = only_error(main, registry)
    assert error.file.endswith("lib.yaml")
    assert error.line == line_of(lib, "Readr")
    assert "'Reader'" in error.hint


def test_missing_include_is_reported_at_the_include(write, registry):
    main = write("main.yaml", """
        include: [nowhere.yaml]
        trees:
          Main:
            Fail
        """)
    error = only_error(main, registry)
    assert (error.file, error.line) == (str(main), 1)
    assert "cannot read" in error.message


def test_xml_files_get_the_same_checks_with_element_lines(write, registry, line_of):
    path = write("tree.xml", """
        <root BTCPP_format="4" main_tree_to_execute="Main">
          <BehaviorTree ID="Main">
            <Sequence>
              <Writer value="a" out="{x}"/>
              <Raeder inp="{x}"/>
              <Inverter/>
            </Sequence>
          </BehaviorTree>
        </root>
        """)
    errors = errors_of(path, registry)
    assert [(e.line, e.message) for e in errors] == [
        (line_of(path, "Raeder"), "unknown node type 'Raeder'"),
        (line_of(path, "Inverter"), "decorator 'Inverter' must have exactly one child, found 0"),
    ]


def test_xml_syntax_error_has_its_line(write):
    path = write("tree.xml", """
        <root BTCPP_format="4">
          <BehaviorTree ID="Main">
            <Fail>
          </BehaviorTree>
        </root>
        """)
    with pytest.raises(TreeFileError) as caught:
        parse_tree_file(path, [])
    (error,) = caught.value.errors
    assert error.line == 4 and "XML syntax error" in error.message


def test_load_tree_raises_tree_file_error_never_raw_exceptions(write, registry):
    path = write("tree.yaml", "trees: [1, 2]\n")
    with pytest.raises(TreeFileError):
        load_tree(path, ROBOTS, registry)
    with pytest.raises(TreeFileError):
        load_tree(write("empty.yaml", ""), ROBOTS, registry)
    with pytest.raises(TreeFileError):
        load_tree(write("tree.txt", "trees: {}"), ROBOTS, registry)


def test_diagnostic_str_format():
    d = Diagnostic("trees/a.yaml", 3, 7, "unknown node type 'X'", "did you mean 'Y'?")
    assert str(d) == "trees/a.yaml:3:7: error: unknown node type 'X' (hint: did you mean 'Y'?)"
    assert str(Diagnostic("f", 1, 1, "m")) == "f:1:1: error: m"
