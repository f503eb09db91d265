"""Parser tests: whole syntax trees from ``almove.lang.parser.parse`` compared against trees
built from the ``almove.lang.ast`` constructors (spans are kept out of equality)."""

from __future__ import annotations

import pytest

from almove.errors import ParseError, SourceEncodingError
from almove.lang.ast import (Abort, Affix, ArmDecl, Assign, Binary, BinaryOp, Block, Boolean,
                             Call, CallStmt, Center, Close, Cobegin, Compare, CompareOp,
                             Construct, Decl, DoUntil, Flag, FlagClause, For, Here, Ident, If,
                             Logic, LogicOp, Magnitude, ModelArg, Monitor, Move, Name, Negate,
                             Not, Number, Open, Param, Pause, Power, Print, ProcDecl, Program,
                             Relation, ResultType, Return, Signal, Stop, String, TypeName,
                             Unfix, Units, ViaPoint, Wait, WhereItem, While, WithClause, Wrt)
from almove.lang.parser import decode_source, is_incomplete, parse

# --- small builders --------------------------------------------------------------------------


def I(name: str) -> Ident:  # noqa: E743 - short on purpose
    return Ident(name)


def N(name: str) -> Name:
    return Name(name)


def num(value: float) -> Number:
    return Number(float(value))


def add(a, b):
    return Binary(BinaryOp.ADD, a, b)


def sub(a, b):
    return Binary(BinaryOp.SUB, a, b)


def mul(a, b):
    return Binary(BinaryOp.MUL, a, b)


def div(a, b):
    return Binary(BinaryOp.DIV, a, b)


def dot(a, b):
    return Binary(BinaryOp.DOT, a, b)


def assign(name: str, value) -> Assign:
    return Assign(I(name), value)


def call_stmt(name: str, *args) -> CallStmt:
    return CallStmt(I(name), tuple(args))


def with_(name: str, relation: Relation, value) -> WithClause:
    return WithClause(I(name), relation, value)


def where(name: str, relation: Relation, value) -> WhereItem:
    return WhereItem(I(name), relation, value)


def secs(n: float) -> Binary:
    return mul(num(n), N("seconds"))


def program(*stmts) -> Program:
    return Program(tuple(stmts))


def only_stmt(source: str):
    tree = parse(source)
    assert isinstance(tree, Program)
    assert len(tree.body) == 1, tree
    return tree.body[0]


def expr_of(text: str):
    stmt = only_stmt(f"x <- {text};")
    assert isinstance(stmt, Assign) and stmt.target == I("x")
    return stmt.value


# --- programs and statement lists --------------------------------------------------------


@pytest.mark.parametrize("source, expected", [
    ("", program()),
    (";;;", program()),
    ("   \n\t\n", program()),
    ("x <- 1", program(assign("x", num(1)))),
    ("x <- 1;", program(assign("x", num(1)))),
    ("x <- 1; ; y <- 2;;", program(assign("x", num(1)), assign("y", num(2)))),
    ("begin end", program(Block(()))),
    ("begin end;", program(Block(()))),
    ("begin ; ; end", program(Block(()))),
    ("begin x <- 1; y <- 2 end",
     program(Block((assign("x", num(1)), assign("y", num(2)))))),
    ("begin x <- 1; y <- 2; end;",
     program(Block((assign("x", num(1)), assign("y", num(2)))))),
    ('begin "insertion" x <- 1; end "insertion"',
     program(Block((assign("x", num(1)),), "insertion", "insertion"))),
    ('begin "insertion" x <- 1 end "insertion";',
     program(Block((assign("x", num(1)),), "insertion", "insertion"))),
    ('begin "Mixed Case" end', program(Block((), "Mixed Case", None))),
    ('begin end "only end"', program(Block((), None, "only end"))),
    ("begin x <- 1 end; y <- 2",
     program(Block((assign("x", num(1)),)), assign("y", num(2)))),
    ("begin begin x <- 1 end; begin end end",
     program(Block((Block((assign("x", num(1)),)), Block(()))))),
])
def test_program_structure(source, expected):
    assert parse(source) == expected


def test_spans_are_present_but_not_compared():
    tree = parse("x <- 1 + 2;")
    assert tree == program(assign("x", add(num(1), num(2))))
    stmt = tree.body[0]
    assert stmt.span is not None
    assert (stmt.span.line, stmt.span.column) == (1, 1)
    assert (stmt.value.span.start, stmt.value.span.end) == (5, 10)


# --- lexical rules -----------------------------------------------------------------------


@pytest.mark.parametrize("source", ["x <- 3", "x := 3", "x ← 3", "x<-3", "x:=3", "x←3"])
def test_assignment_arrows(source):
    assert parse(source) == program(assign("x", num(3)))


@pytest.mark.parametrize("source, expected", [
    ("X <- Y", program(assign("x", N("y")))),
    ("Part_2 <- XHAT", program(assign("part_2", N("xhat")))),
    ("SCALAR S", program(Decl(TypeName.SCALAR, (I("s"),)))),
    ("Distance Scalar D", program(Decl(TypeName.SCALAR, (I("d"),), I("distance")))),
    ("BEGIN X <- 1 END", program(Block((assign("x", num(1)),)))),
    ("MOVE BARM TO C WITH DURATION = 3*SECONDS",
     program(Move(I("barm"), N("c"), clauses=(with_("duration", Relation.EQ, secs(3)),)))),
    ("Move Arm To Here", program(Move(I("barm"), Here()))),
    ("IF TRUE THEN STOP ELSE PAUSE 1",
     program(If(Boolean(True), Stop(), Pause(num(1))))),
    ("X <- VECTOR(1, 2, 3)",
     program(assign("x", Construct(TypeName.VECTOR, (num(1), num(2), num(3)))))),
    ("X <- Sin(A) AND NOT B OR FALSE",
     program(assign("x", Logic(LogicOp.OR,
                               Logic(LogicOp.AND, Call(I("sin"), (N("a"),)), Not(N("b"))),
                               Boolean(False))))),
    ("X <- A WRT F", program(assign("x", Wrt(N("a"), N("f"))))),
    ("AFFIX P TO Q RIGIDLY", program(Affix(I("p"), I("q"), None, True))),
    ("PRINT(ABC)", program(Print((N("abc"),)))),
])
def test_case_insensitive_keywords_and_names(source, expected):
    assert parse(source) == expected


@pytest.mark.parametrize("source, expected", [
    # names that merely start with a keyword are names
    ("commentary <- 1; comments := 2",
     program(assign("commentary", num(1)), assign("comments", num(2)))),
    ("movement <- scalars", program(assign("movement", N("scalars")))),
    ("rotation <- frame1 + vector_x", program(assign("rotation", add(N("frame1"), N("vector_x"))))),
    ("armx <- army + arm_1", program(assign("armx", add(N("army"), N("arm_1"))))),
    ("heres <- trueish + false_", program(assign("heres", add(N("trueish"), N("false_"))))),
    ("print_count <- ending", program(assign("print_count", N("ending")))),
    ("dox <- x_until", program(assign("dox", N("x_until")))),
])
def test_names_that_begin_with_keywords(source, expected):
    assert parse(source) == expected


@pytest.mark.parametrize("text, value", [
    ("12", 12.0), ("0.5", 0.5), ("1e-3", 0.001), ("2E3", 2000.0), ("2.5e+2", 250.0),
    ("007", 7.0),
])
def test_numbers(text, value):
    assert expr_of(text) == Number(value)


@pytest.mark.parametrize("text, value", [
    ('"hello"', "hello"), ('""', ""), ('"Keep Case"', "Keep Case"),
    ('"{ not a comment }"', "{ not a comment }"), ('"-- nor this"', "-- nor this"),
    ('"comment; neither"', "comment; neither"), ('"x <- 1; y"', "x <- 1; y"),
])
def test_strings(text, value):
    assert expr_of(text) == String(value)


@pytest.mark.parametrize("source", [
    "{ a comment } x <- 1;",
    "x { inside } <- { an } 1 { expression };",
    "{ a comment\n  across several\n  lines; with x <- 2 inside }\nx <- 1;",
    "comment this is ignored; x <- 1;",
    "COMMENT upper case too; x <- 1;",
    "comment across\n   two lines; x <- 1",
    "x <- 1; comment trailing;",
    "-- a dash comment\nx <- 1; -- another\n",
    "x <- 1 -- no newline at the end",
    "x <- 1; {x <- 2;} -- y <- 3;\n",
    "comment { braces } inside; x <- 1",
    "{ -- dashes inside braces }x <- 1",
])
def test_comments(source):
    assert parse(source) == program(assign("x", num(1)))


def test_lines_are_counted_through_comments():
    with pytest.raises(ParseError) as info:
        parse("{ one\n two\n} comment three\n four; -- five\nx <- 1 2")
    assert (info.value.span.line, info.value.span.column) == (5, 8)


# --- declarations ------------------------------------------------------------------------


@pytest.mark.parametrize("type_name", [t for t in TypeName if t is not TypeName.ARM])  # `arm a = MODEL`
def test_declaration_of_every_type(type_name):
    assert parse(f"{type_name.value} a;") == program(Decl(type_name, (I("a"),)))


@pytest.mark.parametrize("source, expected", [
    ("scalar s", Decl(TypeName.SCALAR, (I("s"),))),
    ("frame a, b", Decl(TypeName.FRAME, (I("a"), I("b")))),
    ("frame a,b,c", Decl(TypeName.FRAME, (I("a"), I("b"), I("c")))),
    ("distance scalar d", Decl(TypeName.SCALAR, (I("d"),), I("distance"))),
    ("time scalar t1, t2", Decl(TypeName.SCALAR, (I("t1"), I("t2")), I("time"))),
    ("angular_velocity vector w", Decl(TypeName.VECTOR, (I("w"),), I("angular_velocity"))),
    ("dimensionless scalar k", Decl(TypeName.SCALAR, (I("k"),), I("dimensionless"))),
    ("event e", Decl(TypeName.EVENT, (I("e"),))),
])
def test_declarations(source, expected):
    assert only_stmt(source) == expected


# --- simple statements -------------------------------------------------------------------


@pytest.mark.parametrize("source, expected", [
    ('print("x =", x, 2*cm)', Print((String("x ="), N("x"), mul(num(2), N("cm"))))),
    ("print()", Print(())),
    ("print(x)", Print((N("x"),))),
    ("abort", Abort(())),
    ("abort()", Abort(())),
    ('abort("gripper failed")', Abort((String("gripper failed"),))),
    ('abort("bad", x)', Abort((String("bad"), N("x")))),
    ("return", Return(None)),
    ("return(e)", Return(N("e"))),
    ("return e + 1", Return(add(N("e"), num(1)))),
    ("units cm", Units((I("cm"),))),
    ("units cm, deg", Units((I("cm"), I("deg")))),
    ("UNITS Inches, Radians", Units((I("inches"), I("radians")))),
    ("pause 2*seconds", Pause(secs(2))),
    ("pause t", Pause(N("t"))),
    ("signal e", Signal(I("e"))),
    ("wait e", Wait(I("e"))),
    ("stop", Stop()),
    ("p", call_stmt("p")),
    ("p(1)", call_stmt("p", num(1))),
    ("grasp(bolt, 2*cm)", call_stmt("grasp", N("bolt"), mul(num(2), N("cm")))),
])
def test_simple_statements(source, expected):
    assert only_stmt(source) == expected
    assert only_stmt(source + ";") == expected


@pytest.mark.parametrize("source, expected", [
    ("affix bolt to barm", Affix(I("bolt"), I("barm"))),
    ("affix bolt to barm rigidly", Affix(I("bolt"), I("barm"), None, True)),
    ("affix bolt to barm nonrigidly", Affix(I("bolt"), I("barm"), None, False)),
    ("affix bolt to barm at t",
     Affix(I("bolt"), I("barm"), N("t"), False)),
    ("affix bolt to feeder at trans(nilrot, vector(0, 0, 1)*cm) rigidly",
     Affix(I("bolt"), I("feeder"),
           Construct(TypeName.TRANS, (N("nilrot"),
                                      mul(Construct(TypeName.VECTOR, (num(0), num(0), num(1))),
                                          N("cm")))),
           True)),
    ("affix bolt to barm at t nonrigidly", Affix(I("bolt"), I("barm"), N("t"), False)),
    ("unfix bolt from barm", Unfix(I("bolt"), I("barm"))),
    ("UNFIX Bolt FROM Feeder", Unfix(I("bolt"), I("feeder"))),
])
def test_affix_and_unfix(source, expected):
    assert only_stmt(source) == expected


@pytest.mark.parametrize("source, expected", [
    ("affix bolt to arm", Affix(I("bolt"), I("barm"))),
    ("unfix bolt from arm", Unfix(I("bolt"), I("barm"))),
    ("p()", CallStmt(I("p"), ())),
])
def test_affix_to_the_arm_alias(source, expected):
    assert only_stmt(source) == expected


@pytest.mark.parametrize("source, expected", [
    ("open bhand to 5*cm", Open(N("bhand"), mul(num(5), N("cm")))),
    ("open hand(a) to d", Open(Call(I("hand"), (N("a"),)), N("d"))),
    ("close bhand", Close(N("bhand"))),
    ("close bhand to 1*cm", Close(N("bhand"), mul(num(1), N("cm")))),
    ("center barm", Center(N("barm"))),
    ("center arm", Center(N("barm"))),
    ("CENTER A", Center(N("a"))),
])
def test_hand_statements(source, expected):
    assert only_stmt(source) == expected


# --- arm declarations --------------------------------------------------------------------


@pytest.mark.parametrize("source, expected", [
    ("arm a = onelink", ArmDecl(I("a"), I("onelink"))),
    ("arm a = onelink()", ArmDecl(I("a"), I("onelink"))),
    ("arm a = onelink(vmax = 10*deg/seconds) at F from joints(30*deg);",
     ArmDecl(I("a"), I("onelink"),
             (ModelArg(I("vmax"), div(mul(num(10), N("deg")), N("seconds"))),),
             N("f"),
             Construct(TypeName.JOINTS, (mul(num(30), N("deg")),)))),
    ("arm a = onelink(vmax = 10*deg/seconds, amax = 20*deg/seconds^2) from joints(30*deg)",
     ArmDecl(I("a"), I("onelink"),
             (ModelArg(I("vmax"), div(mul(num(10), N("deg")), N("seconds"))),
              ModelArg(I("amax"), div(mul(num(20), N("deg")),
                                      Power(N("seconds"), num(2))))),
             None,
             Construct(TypeName.JOINTS, (mul(num(30), N("deg")),)))),
    ('arm u = urdf("x.urdf", tip = "tool0");',
     ArmDecl(I("u"), I("urdf"),
             (ModelArg(None, String("x.urdf")), ModelArg(I("tip"), String("tool0"))))),
    ('arm u = urdf("robots/Arm.urdf")',
     ArmDecl(I("u"), I("urdf"), (ModelArg(None, String("robots/Arm.urdf")),))),
    ("arm barm = ur5 from joints(0, 0, 0, 0, 0, 0)",
     ArmDecl(I("barm"), I("ur5"), (),
             None, Construct(TypeName.JOINTS, tuple(num(0) for _ in range(6))))),
    ("ARM R = PLANAR2R(L1 = 1*M, L2 = 0.5*M) AT STATION",
     ArmDecl(I("r"), I("planar2r"),
             (ModelArg(I("l1"), mul(num(1), N("m"))), ModelArg(I("l2"), mul(num(0.5), N("m")))),
             N("station"))),
    ("arm a = puma560 at frame(nilrot, vector(1, 0, 0))",
     ArmDecl(I("a"), I("puma560"), (),
             Construct(TypeName.FRAME, (N("nilrot"),
                                        Construct(TypeName.VECTOR, (num(1), num(0), num(0))))))),
])
def test_arm_declarations(source, expected):
    assert only_stmt(source) == expected


@pytest.mark.parametrize("text", ["arm", "ARM", "Arm"])
def test_the_word_arm_alone_means_barm(text):
    assert expr_of(text) == N("barm")
    assert only_stmt(f"move {text} to c") == Move(I("barm"), N("c"))


# --- control flow ------------------------------------------------------------------------


X1 = assign("x", num(1))
X2 = assign("x", num(2))
X3 = assign("x", num(3))


@pytest.mark.parametrize("source, expected", [
    ("if a then x <- 1", If(N("a"), X1)),
    ("if a then x <- 1 else x <- 2", If(N("a"), X1, X2)),
    ("if a then begin x <- 1 end else begin x <- 2; end",
     If(N("a"), Block((X1,)), Block((X2,)))),
    # the dangling else binds to the nearest if
    ("if a then if b then x <- 1 else x <- 2", If(N("a"), If(N("b"), X1, X2))),
    ("if a then if b then x <- 1 else x <- 2 else x <- 3",
     If(N("a"), If(N("b"), X1, X2), X3)),
    ("if a then begin if b then x <- 1 end else x <- 2",
     If(N("a"), Block((If(N("b"), X1),)), X2)),
    ("if a then x <- 1 else if b then x <- 2 else x <- 3",
     If(N("a"), X1, If(N("b"), X2, X3))),
    ("if a then while b do if c then x <- 1 else x <- 2",
     If(N("a"), While(N("b"), If(N("c"), X1, X2)))),
    ("if x > 0 and y ≤ 2 then stop",
     If(Logic(LogicOp.AND, Compare(CompareOp.GT, N("x"), num(0)),
              Compare(CompareOp.LE, N("y"), num(2))), Stop())),
])
def test_if(source, expected):
    assert only_stmt(source) == expected


def test_if_then_else_followed_by_more_statements():
    assert parse("if a then x <- 1 else x <- 2; x <- 3") == program(If(N("a"), X1, X2), X3)


@pytest.mark.parametrize("source, expected", [
    ("while x < 3 do x <- x + 1",
     While(Compare(CompareOp.LT, N("x"), num(3)), assign("x", add(N("x"), num(1))))),
    ("while true do begin x <- 1; x <- 2 end", While(Boolean(True), Block((X1, X2)))),
    ("while a do while b do stop", While(N("a"), While(N("b"), Stop()))),
])
def test_while(source, expected):
    assert only_stmt(source) == expected


@pytest.mark.parametrize("source, expected", [
    ("do x <- 1 until a", DoUntil((X1,), N("a"))),
    ("do x <- 1; x <- 2 until a", DoUntil((X1, X2), N("a"))),
    ("do x <- 1; x <- 2; until x > 3",
     DoUntil((X1, X2), Compare(CompareOp.GT, N("x"), num(3)))),
    ("do until a", DoUntil((), N("a"))),
    ("do begin x <- 1 end until not a", DoUntil((Block((X1,)),), Not(N("a")))),
    ("do do x <- 1 until a; x <- 2 until b", DoUntil((DoUntil((X1,), N("a")), X2), N("b"))),
    ("do if a then x <- 1 else x <- 2; x <- 3 until b",
     DoUntil((If(N("a"), X1, X2), X3), N("b"))),
])
def test_do_until(source, expected):
    assert only_stmt(source) == expected


@pytest.mark.parametrize("arrow", ["<-", ":=", "←"])
def test_for(arrow):
    assert only_stmt(f"for i {arrow} 1 step 2 until n*2 do print(i)") == For(
        I("i"), num(1), num(2), mul(N("n"), num(2)), Print((N("i"),)))


@pytest.mark.parametrize("source, expected", [
    ("for i <- 10 step -1 until 0 do begin x <- i; stop end",
     For(I("i"), num(10), Negate(num(1)), num(0), Block((assign("x", N("i")), Stop())))),
    ("FOR I <- A STEP B UNTIL C DO FOR J <- 1 STEP 1 UNTIL I DO P(I, J)",
     For(I("i"), N("a"), N("b"), N("c"),
         For(I("j"), num(1), num(1), N("i"), call_stmt("p", N("i"), N("j"))))),
])
def test_for_nested(source, expected):
    assert only_stmt(source) == expected


@pytest.mark.parametrize("source, expected", [
    ("cobegin move a to x; move b to y coend",
     Cobegin((Move(I("a"), N("x")), Move(I("b"), N("y"))))),
    ("cobegin move a to x; move b to y; coend;",
     Cobegin((Move(I("a"), N("x")), Move(I("b"), N("y"))))),
    ("COBEGIN begin move a to x; signal e end; begin wait e; move b to y end COEND",
     Cobegin((Block((Move(I("a"), N("x")), Signal(I("e")))),
              Block((Wait(I("e")), Move(I("b"), N("y"))))))),
    ("cobegin coend", Cobegin(())),
])
def test_cobegin(source, expected):
    assert only_stmt(source) == expected


# --- procedures ----------------------------------------------------------------------------


@pytest.mark.parametrize("source, expected", [
    ("procedure p; stop", ProcDecl(I("p"), (), Stop())),
    ("procedure p; begin print(1) end",
     ProcDecl(I("p"), (), Block((Print((num(1),)),)))),
    ("procedure p(frame f; scalar s); stop",
     ProcDecl(I("p"), (Param(I("f"), TypeName.FRAME), Param(I("s"), TypeName.SCALAR)), Stop())),
    ("procedure p(frame f); move barm to f",
     ProcDecl(I("p"), (Param(I("f"), TypeName.FRAME),), Move(I("barm"), N("f")))),
    ("scalar procedure f(distance scalar d; frame a, b); return(d)",
     ProcDecl(I("f"),
              (Param(I("d"), TypeName.SCALAR, I("distance")),
               Param(I("a"), TypeName.FRAME), Param(I("b"), TypeName.FRAME)),
              Return(N("d")),
              ResultType(TypeName.SCALAR))),
    ("distance scalar procedure reach(frame a); begin scalar r; r <- 1*cm; return(r) end",
     ProcDecl(I("reach"), (Param(I("a"), TypeName.FRAME),),
              Block((Decl(TypeName.SCALAR, (I("r"),)), assign("r", mul(num(1), N("cm"))),
                     Return(N("r")))),
              ResultType(TypeName.SCALAR, I("distance")))),
    ("frame procedure g; return(station)",
     ProcDecl(I("g"), (), Return(N("station")), ResultType(TypeName.FRAME))),
    ("PROCEDURE Q(Time Scalar T, U; Vector V); PAUSE T",
     ProcDecl(I("q"), (Param(I("t"), TypeName.SCALAR, I("time")),
                       Param(I("u"), TypeName.SCALAR, I("time")),
                       Param(I("v"), TypeName.VECTOR)),
              Pause(N("t")))),
])
def test_procedures(source, expected):
    assert only_stmt(source) == expected


def test_procedure_then_call():
    assert parse("procedure p(scalar s); print(s); p(2); q") == program(
        ProcDecl(I("p"), (Param(I("s"), TypeName.SCALAR),), Print((N("s"),))),
        call_stmt("p", num(2)), call_stmt("q"))


def test_function_procedure_used_in_expression():
    assert parse("scalar procedure sq(scalar v); return(v*v); x <- sq(3) + 1;") == program(
        ProcDecl(I("sq"), (Param(I("v"), TypeName.SCALAR),), Return(mul(N("v"), N("v"))),
                 ResultType(TypeName.SCALAR)),
        assign("x", add(Call(I("sq"), (num(3),)), num(1))))


# --- the move statement ------------------------------------------------------------------


@pytest.mark.parametrize("source, expected", [
    # the seed forms (docs/motion.md)
    ("move barm to c with duration = 3*seconds",
     Move(I("barm"), N("c"), clauses=(with_("duration", Relation.EQ, secs(3)),))),
    ("move barm to c linearly with duration = 3*seconds",
     Move(I("barm"), N("c"), clauses=(FlagClause(Flag.LINEARLY),
                                      with_("duration", Relation.EQ, secs(3))))),
    ("move barm to c", Move(I("barm"), N("c"))),
    ("move barm to c via b", Move(I("barm"), N("c"), (ViaPoint(N("b")),))),
    ("move barm to c via b, a, d",
     Move(I("barm"), N("c"), (ViaPoint(N("b")), ViaPoint(N("a")), ViaPoint(N("d"))))),
    ("move barm to c via b with duration = 6*seconds",
     Move(I("barm"), N("c"), (ViaPoint(N("b")),),
          (with_("duration", Relation.EQ, secs(6)),))),
    ("move barm to c via b where duration = 3*seconds",
     Move(I("barm"), N("c"), (ViaPoint(N("b"), (where("duration", Relation.EQ, secs(3)),)),))),
    ("move barm to c via b, a with duration = 6*seconds linearly",
     Move(I("barm"), N("c"), (ViaPoint(N("b")), ViaPoint(N("a"))),
          (with_("duration", Relation.EQ, secs(6)), FlagClause(Flag.LINEARLY)))),
    # several where items on one via point
    ("move barm to c via b where duration = 2*seconds where velocity = v, c2",
     Move(I("barm"), N("c"),
          (ViaPoint(N("b"), (where("duration", Relation.EQ, secs(2)),
                             where("velocity", Relation.EQ, N("v")))),
           ViaPoint(N("c2"))))),
    ("move barm to c via b where duration >= 1*seconds, d where velocity = joints(1, 2) "
     "where duration ≤ 2*seconds",
     Move(I("barm"), N("c"),
          (ViaPoint(N("b"), (where("duration", Relation.GE, secs(1)),)),
           ViaPoint(N("d"), (where("velocity", Relation.EQ,
                                   Construct(TypeName.JOINTS, (num(1), num(2)))),
                             where("duration", Relation.LE, secs(2))))))),
    # targets
    ("move arm to here - 2*cm*zhat",
     Move(I("barm"), sub(Here(), mul(mul(num(2), N("cm")), N("zhat"))))),
    ("move barm to ⊗ + vector(0, 0, 1)*cm",
     Move(I("barm"), add(Here(), mul(Construct(TypeName.VECTOR, (num(0), num(0), num(1))),
                                     N("cm"))))),
    ("move barm to joints(0, 90*deg)",
     Move(I("barm"), Construct(TypeName.JOINTS, (num(0), mul(num(90), N("deg")))))),
    ("move bolt to feeder * trans(rot(zhat, 90*deg), nilvect)",
     Move(I("bolt"), mul(N("feeder"), Construct(TypeName.TRANS, (
         Construct(TypeName.ROT, (N("zhat"), mul(num(90), N("deg")))), N("nilvect")))))),
])
def test_move_target_and_via(source, expected):
    assert only_stmt(source) == expected


@pytest.mark.parametrize("clause_text, clause", [
    ("with duration = 3*seconds", with_("duration", Relation.EQ, secs(3))),
    ("with duration <= 3*seconds", with_("duration", Relation.LE, secs(3))),
    ("with duration >= 3*seconds", with_("duration", Relation.GE, secs(3))),
    ("with duration ≤ 3*seconds", with_("duration", Relation.LE, secs(3))),
    ("with duration ≥ 3*seconds", with_("duration", Relation.GE, secs(3))),
    ("with speed_factor = 0.5", with_("speed_factor", Relation.EQ, num(0.5))),
    ("with velocity <= v", with_("velocity", Relation.LE, N("v"))),
    ("with acceleration <= 2*rad/seconds^2",
     with_("acceleration", Relation.LE,
           div(mul(num(2), N("rad")), Power(N("seconds"), num(2))))),
    ("with speed = 0.1*m/seconds",
     with_("speed", Relation.EQ, div(mul(num(0.1), N("m")), N("seconds")))),
    ("with departure = 5*cm*zhat",
     with_("departure", Relation.EQ, mul(mul(num(5), N("cm")), N("zhat")))),
    ("with approach = zhat*2*cm wrt feeder",
     with_("approach", Relation.EQ, Wrt(mul(mul(N("zhat"), num(2)), N("cm")), N("feeder")))),
    ("with profile = lspb", with_("profile", Relation.EQ, N("lspb"))),
    ("with synchronized = false", with_("synchronized", Relation.EQ, Boolean(False))),
    ("with solver = ik", with_("solver", Relation.EQ, N("ik"))),
    ("WITH Profile = Quintic", with_("profile", Relation.EQ, N("quintic"))),
    ("linearly", FlagClause(Flag.LINEARLY)),
    ("circularly", FlagClause(Flag.CIRCULARLY)),
    ("directly", FlagClause(Flag.DIRECTLY)),
    ("LINEARLY", FlagClause(Flag.LINEARLY)),
    ("on force(zhat) > 5*newtons do stop",
     Monitor(Compare(CompareOp.GT, Call(I("force"), (N("zhat"),)), mul(num(5), N("newtons"))),
             Stop())),
    ('on |pos(barm) - pos(f)| < 1*mm do abort("too close")',
     Monitor(Compare(CompareOp.LT,
                     Magnitude(sub(Call(I("pos"), (N("barm"),)), Call(I("pos"), (N("f"),)))),
                     mul(num(1), N("mm"))),
             Abort((String("too close"),)))),
    ("on done do signal e", Monitor(N("done"), Signal(I("e")))),
    ("on a do begin print(1); stop end",
     Monitor(N("a"), Block((Print((num(1),)), Stop())))),
    ("on a do if b then stop else abort",
     Monitor(N("a"), If(N("b"), Stop(), Abort(())))),
])
def test_move_clause_forms(clause_text, clause):
    assert only_stmt(f"move barm to c {clause_text};") == Move(I("barm"), N("c"),
                                                               clauses=(clause,))
    assert only_stmt(f"move barm to c via b {clause_text}") == Move(
        I("barm"), N("c"), (ViaPoint(N("b")),), (clause,))


def test_move_with_many_clauses_in_order():
    source = ("move barm to c via b where duration = 2*seconds, d "
              "with duration ≤ 6*seconds linearly on a > b do stop directly "
              "with speed_factor >= 0.5 circularly on c do stop")
    assert only_stmt(source) == Move(
        I("barm"), N("c"),
        (ViaPoint(N("b"), (where("duration", Relation.EQ, secs(2)),)), ViaPoint(N("d"))),
        (with_("duration", Relation.LE, secs(6)),
         FlagClause(Flag.LINEARLY),
         Monitor(Compare(CompareOp.GT, N("a"), N("b")), Stop()),
         FlagClause(Flag.DIRECTLY),
         with_("speed_factor", Relation.GE, num(0.5)),
         FlagClause(Flag.CIRCULARLY),
         Monitor(N("c"), Stop())))


def test_move_in_a_program():
    source = """
    begin "pick"
        frame grasp;                    -- where to grasp
        grasp <- frame(rot(xhat, 180*deg), vector(0.4, 0, 0.1)*m);
        move barm to grasp via grasp + 5*cm*zhat with duration = 2*seconds;
        close bhand;
        affix bolt to barm;
    end "pick";
    """
    assert parse(source) == program(Block((
        Decl(TypeName.FRAME, (I("grasp"),)),
        assign("grasp", Construct(TypeName.FRAME, (
            Construct(TypeName.ROT, (N("xhat"), mul(num(180), N("deg")))),
            mul(Construct(TypeName.VECTOR, (num(0.4), num(0), num(0.1))), N("m"))))),
        Move(I("barm"), N("grasp"),
             (ViaPoint(add(N("grasp"), mul(mul(num(5), N("cm")), N("zhat")))),),
             (with_("duration", Relation.EQ, secs(2)),)),
        Close(N("bhand")),
        Affix(I("bolt"), I("barm")),
    ), "pick", "pick"))


# --- expressions: atoms ------------------------------------------------------------------


@pytest.mark.parametrize("text, expected", [
    ("here", Here()),
    ("HERE", Here()),
    ("⊗", Here()),
    ("true", Boolean(True)),
    ("TRUE", Boolean(True)),
    ("False", Boolean(False)),
    ("station", N("station")),
    ("pi", N("pi")),
    ("|v|", Magnitude(N("v"))),
    ("|a - b|", Magnitude(sub(N("a"), N("b")))),
    ("|a| * |b|", mul(Magnitude(N("a")), Magnitude(N("b")))),
    ("|v|^2", Power(Magnitude(N("v")), num(2))),
    ("(a)", N("a")),
    ("((a))", N("a")),
    ("sin(x)", Call(I("sin"), (N("x"),))),
    ("f()", Call(I("f"), ())),
    ("atan2(y, x)", Call(I("atan2"), (N("y"), N("x")))),
    ("POS(F)", Call(I("pos"), (N("f"),))),
    ("max(a, b + c, -d)", Call(I("max"), (N("a"), add(N("b"), N("c")), Negate(N("d"))))),
    ("f(g(h(1)))", Call(I("f"), (Call(I("g"), (Call(I("h"), (num(1),)),)),))),
    ("vector(1, 2, 3)", Construct(TypeName.VECTOR, (num(1), num(2), num(3)))),
    ("vector()", Construct(TypeName.VECTOR, ())),
    ("rot(zhat, 90*deg)", Construct(TypeName.ROT, (N("zhat"), mul(num(90), N("deg"))))),
    ("frame(nilrot, v)", Construct(TypeName.FRAME, (N("nilrot"), N("v")))),
    ("trans(r, vector(0, 0, 1))",
     Construct(TypeName.TRANS, (N("r"), Construct(TypeName.VECTOR, (num(0), num(0), num(1)))))),
    ("joints(30*deg, 0, -45*deg)",
     Construct(TypeName.JOINTS, (mul(num(30), N("deg")), num(0),
                                 mul(Negate(num(45)), N("deg"))))),
    ("VECTOR(1, 2, 3)", Construct(TypeName.VECTOR, (num(1), num(2), num(3)))),
    ('"s"', String("s")),
])
def test_atoms(text, expected):
    assert expr_of(text) == expected


# --- expressions: precedence -------------------------------------------------------------


a, b, c, d = N("a"), N("b"), N("c"), N("d")


@pytest.mark.parametrize("text, expected", [
    # or < and < not
    ("a or b and c", Logic(LogicOp.OR, a, Logic(LogicOp.AND, b, c))),
    ("a and b or c", Logic(LogicOp.OR, Logic(LogicOp.AND, a, b), c)),
    ("a or b or c", Logic(LogicOp.OR, Logic(LogicOp.OR, a, b), c)),
    ("a and b and c", Logic(LogicOp.AND, Logic(LogicOp.AND, a, b), c)),
    ("not a and b", Logic(LogicOp.AND, Not(a), b)),
    ("a and not b", Logic(LogicOp.AND, a, Not(b))),
    ("not a or not b", Logic(LogicOp.OR, Not(a), Not(b))),
    ("not not a", Not(Not(a))),
    ("(a or b) and c", Logic(LogicOp.AND, Logic(LogicOp.OR, a, b), c)),
    ("not (a and b)", Not(Logic(LogicOp.AND, a, b))),
    # not < comparison
    ("not a = b", Not(Compare(CompareOp.EQ, a, b))),
    ("a < b and c > d",
     Logic(LogicOp.AND, Compare(CompareOp.LT, a, b), Compare(CompareOp.GT, c, d))),
    # comparison < wrt
    ("a wrt c = b", Compare(CompareOp.EQ, Wrt(a, c), b)),
    ("a = b wrt c", Compare(CompareOp.EQ, a, Wrt(b, c))),
    # wrt < + -
    ("a + b wrt c", Wrt(add(a, b), c)),
    ("a wrt b - c", Wrt(a, sub(b, c))),
    ("a wrt b wrt c", Wrt(Wrt(a, b), c)),
    # comparison < + -
    ("a + b < c * d", Compare(CompareOp.LT, add(a, b), mul(c, d))),
    # + - < * / .
    ("a + b * c", add(a, mul(b, c))),
    ("a * b + c", add(mul(a, b), c)),
    ("a - b - c", sub(sub(a, b), c)),
    ("a - b + c", add(sub(a, b), c)),
    ("a / b / c", div(div(a, b), c)),
    ("a * b / c", div(mul(a, b), c)),
    ("a . b * c", mul(dot(a, b), c)),
    ("a + b . c", add(a, dot(b, c))),
    ("v.w", dot(N("v"), N("w"))),
    ("1.5.w", dot(num(1.5), N("w"))),
    ("(a + b) * c", mul(add(a, b), c)),
    # * / . < unary minus
    ("-a * b", mul(Negate(a), b)),
    ("a * -b", mul(a, Negate(b))),
    ("-a . b", dot(Negate(a), b)),
    ("a - -b", sub(a, Negate(b))),
    ("- -a", Negate(Negate(a))),
    ("-(a + b)", Negate(add(a, b))),
    ("+a", a),
    ("a + +b", add(a, b)),
    # unary minus < ^
    ("-a^2", Negate(Power(a, num(2)))),
    ("-2^2", Negate(Power(num(2), num(2)))),
    ("a^b * c", mul(Power(a, b), c)),
    ("a * b^c", mul(a, Power(b, c))),
    ("seconds^2", Power(N("seconds"), num(2))),
    ("20*deg/seconds^2", div(mul(num(20), N("deg")), Power(N("seconds"), num(2)))),
    # ^ is right associative and its right operand may be a unary minus
    ("a^b^c", Power(a, Power(b, c))),
    ("a^-b", Power(a, Negate(b))),
    ("2^-1", Power(num(2), Negate(num(1)))),
    ("a^-b*c", mul(Power(a, Negate(b)), c)),
    ("a^-b^c", Power(a, Negate(Power(b, c)))),
    ("(a + b)^2", Power(add(a, b), num(2))),
    ("f(a)^2", Power(Call(I("f"), (a,)), num(2))),
    # here and ⊗ in arithmetic
    ("here - 2*cm*zhat", sub(Here(), mul(mul(num(2), N("cm")), N("zhat")))),
    ("⊗ * t", mul(Here(), N("t"))),
    ("zhat wrt ⊗", Wrt(N("zhat"), Here())),
    # everything at once
    ("not -a^2 * b + c wrt d > 0 and true or false",
     Logic(LogicOp.OR,
           Logic(LogicOp.AND,
                 Not(Compare(CompareOp.GT,
                             Wrt(add(mul(Negate(Power(a, num(2))), b), c), d),
                             num(0))),
                 Boolean(True)),
           Boolean(False))),
])
def test_precedence(text, expected):
    assert expr_of(text) == expected


@pytest.mark.parametrize("symbol, op", [
    ("=", CompareOp.EQ), ("<>", CompareOp.NE), ("≠", CompareOp.NE),
    ("<", CompareOp.LT), ("<=", CompareOp.LE), ("≤", CompareOp.LE),
    (">", CompareOp.GT), (">=", CompareOp.GE), ("≥", CompareOp.GE),
])
def test_comparison_operators(symbol, op):
    assert expr_of(f"a {symbol} b") == Compare(op, a, b)
    assert expr_of(f"a{symbol}b") == Compare(op, a, b)


def test_comparison_with_negative_number_needs_space():
    assert expr_of("a < -1") == Compare(CompareOp.LT, a, Negate(num(1)))


# --- syntax errors -----------------------------------------------------------------------


def parse_error(source: str) -> ParseError:
    with pytest.raises(ParseError) as info:
        parse(source)
    return info.value


def test_parse_error_is_a_static_error():
    from almove.errors import EXIT_STATIC, StaticError
    error = parse_error("x <- ;")
    assert isinstance(error, StaticError)
    assert error.exit_code == EXIT_STATIC


@pytest.mark.parametrize("source, line, column, hint", [
    ("if a then x <- 1; else x <- 2", 1, 19,
     "a ';' before 'else' ends the if statement: remove it"),
    ("begin\n  if a then\n    x <- 1;\n  else\n    x <- 2\nend", 4, 3,
     "a ';' before 'else' ends the if statement: remove it"),
    ("x = 3", 1, 3, "assignment is written '<-' (or ':=' or '←'); '=' compares"),
    ("begin\n  x = 3;\nend", 2, 5, "assignment is written '<-' (or ':=' or '←'); '=' compares"),
    ("for i = 1 step 1 until 3 do stop", 1, 7,
     "assignment is written '<-' (or ':=' or '←'); '=' compares"),
    ("if x<-1 then y <- 2", 1, 5, "'<-' assigns; to compare with a negative number write '< -'"),
    ("x <- 1\ny <- 2", 2, 1, "is a ';' missing before it?"),
    ("x <- 1;\ny <- 2 3;", 2, 8, "is a ';' missing before it?"),
    ("x <- 3 $ 4;", 1, 8, None),
    ("x <- a < b < c", 1, 12, None),
    # a word near a keyword that may come there is a misspelt keyword, not a missing ';'
    ("move barm to f linear;", 1, 16, "did you mean 'linearly'?"),
    ("move barm to f whith duration = 2*seconds;", 1, 16, "did you mean 'with'?"),
    ("procedure go(scalar a, frame f); print(a);", 1, 24,
     "parameter groups are separated by ';', as in `procedure go(arm a; frame f)`"),
    ("procedure go(arm a, frame f); move a to f;", 1, 21,
     "parameter groups are separated by ';', as in `procedure go(arm a; frame f)`"),
    ("frame a, scalar b;", 1, 10, None),
])
def test_syntax_error_position_and_hint(source, line, column, hint):
    error = parse_error(source)
    assert (error.span.line, error.span.column) == (line, column)
    assert error.hint == hint


def test_error_messages_name_the_token_and_what_was_expected():
    assert parse_error("for i = 1 step 1 until 3 do stop").message == \
        "unexpected '='; expected ':=', '<-' or '←'"
    assert parse_error("x <- 3 $ 4;").message == "unexpected character '$'"
    assert parse_error("x <- 1 2").message.startswith("unexpected number 2")
    assert parse_error("x <- 1\ny <- 2").message.startswith("unexpected name 'y'")


@pytest.mark.parametrize("source, line, column", [
    ("{ never closed", 1, 1),
    ("x <- 1; { oops", 1, 9),
    ("x <- 1;\n\n  { oops\n more", 3, 3),
])
def test_unterminated_brace_comment(source, line, column):
    error = parse_error(source)
    assert "comment is never closed" in error.message
    assert (error.span.line, error.span.column) == (line, column)
    assert error.at_end is True
    assert is_incomplete(source)


@pytest.mark.parametrize("source, line, column, at_end", [
    ('print("abc', 1, 7, True),
    ('x <- 1;\n  print("abc', 2, 9, True),
    ('print("abc\n")', 1, 7, False),  # strings end on the line they start
])
def test_unterminated_string(source, line, column, at_end):
    error = parse_error(source)
    assert "string is never closed" in error.message
    assert error.hint == 'add the closing "'
    assert (error.span.line, error.span.column) == (line, column)
    assert error.at_end is at_end
    assert is_incomplete(source) is at_end


def test_program_ending_in_the_middle_of_a_statement():
    error = parse_error("begin\n  x <- 1\n\n")
    assert error.at_end is True
    assert (error.span.line, error.span.column) == (2, 9)
    assert error.message == "the program ends in the middle of a statement (expected 'end')"
    assert error.hint == "is a ';', an 'end' or a closing parenthesis missing?"


@pytest.mark.parametrize("source, incomplete", [
    ("begin x <- 1", True),
    ("begin x <- 1;", True),
    ("begin\n  move barm to c\n", True),
    ("if a then", True),
    ("x <- (1 + 2", True),
    ("x <-", True),
    ("do x <- 1", True),
    ("cobegin stop", True),
    ("{ a comment that goes on", True),
    ('print("abc', True),
    ("", False),
    ("x <- 1;", False),
    ("begin x <- 1 end", False),
    ("begin x <- 1 end;", False),
    ("x <- 3 $ 4;", False),
    ("x <- 1 2", False),
    ("if a then x <- 1; else x <- 2", False),
    ("end", False),
])
def test_is_incomplete(source, incomplete):
    assert is_incomplete(source) is incomplete


# --- decode_source -----------------------------------------------------------------------


@pytest.mark.parametrize("data, text", [
    (b"x <- 1;", "x <- 1;"),
    (b"\xef\xbb\xbfx <- 1;", "x <- 1;"),
    (b"\xef\xbb\xbf", ""),
    (b"", ""),
    ("x ← ⊗; y <- a ≤ b".encode("utf-8"), "x ← ⊗; y <- a ≤ b"),
    (b"x <- 1;\r\n", "x <- 1;\r\n"),
])
def test_decode_source(data, text):
    assert decode_source(data) == text


def test_decode_source_strips_only_a_leading_bom():
    assert decode_source(b"a\xef\xbb\xbf") == "a\ufeff"


@pytest.mark.parametrize("data, line, column, words", [
    (b"\x00", 1, 1, "NUL"),
    (b"ab\ncd\x00ef", 2, 3, "NUL"),
    (b"\xff", 1, 1, "UTF-8"),
    (b"x <- 1;\n  \xff", 2, 3, "UTF-8"),
    (b"print(\"caf\xe9\")", 1, 11, "UTF-8"),  # Latin-1, not UTF-8
])
def test_decode_source_rejects_non_text(data, line, column, words):
    with pytest.raises(SourceEncodingError) as info:
        decode_source(data)
    assert words in info.value.message
    assert (info.value.span.line, info.value.span.column) == (line, column)


def test_invalid_utf8_error_names_the_byte_and_hints():
    with pytest.raises(SourceEncodingError) as info:
        decode_source(b"ok\n\xc3(")
    assert "0xc3" in info.value.message
    assert info.value.hint == "save the program as UTF-8"


def test_nul_takes_precedence_over_bad_utf8():
    with pytest.raises(SourceEncodingError) as info:
        decode_source(b"\xff\x00")
    assert "NUL" in info.value.message
    assert info.value.span.column == 2


def test_decoded_source_parses():
    assert parse(decode_source("\ufeffX ← 1;".encode("utf-8"))) == program(assign("x", num(1)))
