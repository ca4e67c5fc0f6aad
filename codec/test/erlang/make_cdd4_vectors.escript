#!/usr/bin/env escript
%% -*- erlang -*-
%%! -noshell
%%
%% make_cdd4_vectors.escript - CPM v2 test vectors in the CDD 4.x wire dialect,
%% built and encoded by Erlang/OTP's asn1 application only (no code of this
%% project's C++ codec is involved), for checking a decoder of that dialect.
%%
%% Usage:
%%   make_cdd4_vectors.escript --asn-dir DIR --out DIR [--cdd 2.4.1|2.2.1]
%%       [--cdd-dir DIR] [--cdd31-dir DIR] [--cross-cdd-dir DIR]
%%       [--cpm-containers-length with-extension-bit|without-extension-bit]
%%       [--seed N] [--work-dir DIR] [--no-oracle] [--verbose]
%%
%% --asn-dir: as for cpm_oracle.escript (the etsi-asn1 root, or a tree with v2/ and
%%   cdd-v2.2.1/, cdd-v2.4.1/ beside it). --cdd: the 4.x edition the vectors are
%%   written in (default 2.4.1). --cdd-dir: where that edition's CDD is, if not in
%%   --asn-dir; --cross-cdd-dir: where the other 4.x edition's CDD is (the one used
%%   for the V2.2.1 = V2.4.1 check); --cdd31-dir: where CDD 3.1 is (default: v2/).
%% --cpm-containers-length: write only that form of the cpmContainers length
%%   (default: both, every vector twice, named ...-nobit and ...-extbit).
%% --seed: the seed of the pseudo-random values (default 1; the same seed gives
%%   the same bytes, on any OTP: the generator is a 64-bit LCG of its own).
%%
%% For each vector NAME the output directory gets
%%   NAME.uper           the bare UPER CollectivePerceptionMessage (CPM-PDU-Descriptions)
%%   NAME.jer.json       the same value in JER (X.697), written by OTP's JER back end
%%                       (asn1ct option jer). OTP 25 cannot JER-encode an open type
%%                       with a table constraint, so containerData is JER-encoded
%%                       as its actual type (PerceivedObjectContainer, ...) by the same
%%                       back end and put in its place, which is what X.697 prescribes
%%                       for an open type. See jer/2 for the one other fix-up.
%%   NAME.as-E.jer.json  only when the bytes also decode completely in the other
%%                       dialect E (2.1.1 for a 4.x vector, the 4.x edition for a
%%                       CDD 3.1 vector): that reading, in JER (with E's member
%%                       names, so it differs from NAME.jer.json even where the values
%%                       are the same, e.g. RadialShape's horizontalOpeningAngleStart)
%%   NAME.diff.txt       when the other dialect reads other values: every differing
%%                       path with both readings
%% and MANIFEST.tsv, one line per vector (tab-separated, with a header line):
%%   name, cdd (edition the bytes were encoded with), containers (form),
%%   ambiguous (yes: the bytes decode completely in the other dialect too, to other
%%   values), other (what the other dialect makes of the bytes: same = the same
%%   values, different = ambiguous, lossy = it decodes but its re-encoding differs
%%   - values out of range or bits left over -, error = it does not decode),
%%   objects (perceived objects in the message), bytes, first_difference (path of
%%   the first value that differs, e.g. payload.cpmContainers[0].containerData.
%%   perceivedObjects[0].classification[0].objectClass.vruSubClass.motorcyclist),
%%   own_reading, other_reading (the values there, as Erlang decodes them), note.
%% Every vector is checked before it is written: Erlang decodes it and re-encodes
%% the same bytes; its JER decodes (OTP jer_decode) to a value that re-encodes the
%% same bytes; 4.x vectors give the same bytes when encoded with the other 4.x
%% edition (V2.2.1 vs V2.4.1). Then cpm_oracle.escript --cdd ... (a separate run)
%% decodes and re-encodes every written .uper (skip with --no-oracle).
%% Exit status: 0 all written and checked; 1 a check failed; 2 usage; 3 the
%% modules cannot be prepared.
-mode(compile).

main(Args) ->
    try
        O = parse_args(Args, #{asn_dir => undefined, out => undefined, cdd => "2.4.1",
                               cdd_dir => undefined, cdd31_dir => undefined,
                               cross_cdd_dir => undefined, forms => [without_bit, with_bit],
                               seed => 1, oracle => true, verbose => false,
                               work_dir => filename:basedir(user_cache, "cpm-erlang-oracle")}),
        halt(run(O))
    catch
        throw:{usage, Fmt, As} ->
            io:format(standard_error, "make_cdd4_vectors: " ++ Fmt ++ "~n~ts", As ++ [usage()]),
            halt(2);
        throw:{fatal, Fmt, As} ->
            io:format(standard_error, "make_cdd4_vectors: " ++ Fmt ++ "~n", As),
            halt(3);
        throw:{check, Fmt, As} ->
            io:format(standard_error, "make_cdd4_vectors: check failed: " ++ Fmt ++ "~n", As),
            halt(1)
    end.

usage() ->
    "usage: make_cdd4_vectors.escript --asn-dir DIR --out DIR [--cdd 2.4.1|2.2.1] [--cdd-dir DIR]\n"
    "         [--cdd31-dir DIR] [--cross-cdd-dir DIR]\n"
    "         [--cpm-containers-length with-extension-bit|without-extension-bit]\n"
    "         [--seed N] [--work-dir DIR] [--no-oracle] [--verbose]\n".

parse_args([], O) ->
    [throw({usage, "--asn-dir is required", []}) || maps:get(asn_dir, O) =:= undefined],
    [throw({usage, "--out is required", []}) || maps:get(out, O) =:= undefined],
    O;
parse_args(["--asn-dir", D | T], O) -> parse_args(T, O#{asn_dir := D});
parse_args(["--out", D | T], O) -> parse_args(T, O#{out := D});
parse_args(["--cdd", E | T], O) when E =:= "2.4.1"; E =:= "2.2.1" -> parse_args(T, O#{cdd := E});
parse_args(["--cdd", E | _], _) -> throw({usage, "bad --cdd ~ts (2.4.1 or 2.2.1: a 4.x edition)", [E]});
parse_args(["--cdd-dir", D | T], O) -> parse_args(T, O#{cdd_dir := D});
parse_args(["--cdd31-dir", D | T], O) -> parse_args(T, O#{cdd31_dir := D});
parse_args(["--cross-cdd-dir", D | T], O) -> parse_args(T, O#{cross_cdd_dir := D});
parse_args(["--cpm-containers-length", "with-extension-bit" | T], O) -> parse_args(T, O#{forms := [with_bit]});
parse_args(["--cpm-containers-length", "without-extension-bit" | T], O) -> parse_args(T, O#{forms := [without_bit]});
parse_args(["--cpm-containers-length", F | _], _) -> throw({usage, "bad --cpm-containers-length ~ts", [F]});
parse_args(["--seed", S | T], O) ->
    case string:to_integer(S) of
        {N, ""} when N >= 0 -> parse_args(T, O#{seed := N});
        _ -> throw({usage, "bad --seed ~ts", [S]})
    end;
parse_args(["--work-dir", D | T], O) -> parse_args(T, O#{work_dir := D});
parse_args(["--no-oracle" | T], O) -> parse_args(T, O#{oracle := false});
parse_args(["--verbose" | T], O) -> parse_args(T, O#{verbose := true});
parse_args([A | _], _) -> throw({usage, "unknown or incomplete argument ~ts", [A]}).

script_dir() -> filename:dirname(filename:absname(escript:script_name())).

load_lib(Mod) ->
    Src = filename:join(script_dir(), atom_to_list(Mod) ++ ".erl"),
    case compile:file(Src, [binary, return_errors]) of
        {ok, Mod, Bin} -> {module, Mod} = code:load_binary(Mod, Src, Bin), ok;
        Err -> throw({fatal, "cannot compile ~ts: ~tp", [Src, Err]})
    end.

%%---------------------------------------------------------------------------
%% Dialects: one compiled module set per (CDD edition, cpmContainers form).
%% All sets define the same module names, so only one is loaded at a time.

-define(MODS, ['ETSI-ITS-CDD', 'CPM-OriginatingStationContainers', 'CPM-SensorInformationContainer',
               'CPM-PerceptionRegionContainer', 'CPM-PerceivedObjectContainer', 'CPM-PDU-Descriptions']).
-define(PDU, 'CPM-PDU-Descriptions').
-define(ROOT, 'CollectivePerceptionMessage').

dialect(O, Cdd, CddDir, Form) ->
    Key = {dialect, Cdd, Form},
    case get(Key) of
        undefined ->
            Dir = cpm_asn1_prep:prepare(
                    #{asn_dir => maps:get(asn_dir, O), version => v2, cdd => Cdd, cdd_dir => CddDir,
                      form => Form, patch => filename:join(script_dir(), "erlang-modules.patch"),
                      cdd_patch => default, rules => [uper, jer], work_dir => maps:get(work_dir, O),
                      verbose => maps:get(verbose, O), script_dir => script_dir()}),
            D = #{cdd => Cdd, form => Form, dir => Dir, recs => cpm_asn1_prep:records(Dir)},
            put(Key, D),
            D;
        D -> D
    end.

use(#{dir := Dir} = D) ->
    case get(loaded) of
        Dir -> ok;
        _ ->
            [begin
                 _ = code:purge(M), _ = code:delete(M), _ = code:purge(M),
                 {module, M} = code:load_abs(filename:join(Dir, atom_to_list(M)))
             end || M <- ?MODS],
            put(loaded, Dir)
    end,
    put(recs, maps:get(recs, D)),
    put(cdd, maps:get(cdd, D)),
    ok.

%%---------------------------------------------------------------------------
%% Main

run(O = #{out := Out, cdd := Cdd4, forms := Forms}) ->
    load_lib(cpm_asn1_prep),
    load_lib(cpm_json),
    Json = cpm_json:install_jsx_shim(),
    Cross4 = case Cdd4 of "2.4.1" -> "2.2.1"; "2.2.1" -> "2.4.1" end,
    ok = filelib:ensure_dir(filename:join(Out, "x")),
    [ok = file:delete(F) || F <- filelib:wildcard(filename:join(Out, "*.uper")) ++
                                 filelib:wildcard(filename:join(Out, "*.jer.json")) ++
                                 filelib:wildcard(filename:join(Out, "*.diff.txt")) ++
                                 filelib:wildcard(filename:join(Out, "MANIFEST.tsv"))],
    io:format(standard_error, "make_cdd4_vectors: CDD V~ts (JSON text layer: ~p), seed ~b, out ~ts~n",
              [Cdd4, Json, maps:get(seed, O), Out]),
    Rows = lists:append(
             [begin
                  D4 = dialect(O, Cdd4, maps:get(cdd_dir, O), Form),
                  DX = dialect(O, Cross4, maps:get(cross_cdd_dir, O), Form),
                  D31 = dialect(O, "2.1.1", maps:get(cdd31_dir, O), Form),
                  [make_vector(O, Spec, Form, D4, DX, D31) || Spec <- specs(Cdd4)]
              end || Form <- Forms]),
    write_manifest(Out, Rows),
    N4 = length([x || #{cdd := C} <- Rows, C =/= "2.1.1"]),
    NX = length([x || #{cross := same} <- Rows]),
    io:format("~b vectors written to ~ts (~b in CDD V~ts, ~b in CDD V2.1.1); "
              "V~ts and V~ts gave identical bytes for ~b of ~b; ambiguous: ~b~n",
              [length(Rows), Out, N4, Cdd4, length(Rows) - N4, Cdd4, Cross4, NX, N4,
               length([x || #{ambiguous := yes} <- Rows])]),
    case maps:get(oracle, O) of
        true -> oracle(O, Rows);
        false -> 0
    end.

%% A vector: build the value in its dialect, encode, check, classify in the other.
make_vector(O, {Base, Cdd, Builder}, Form, D4, DX, D31) ->
    Name = Base ++ form_suffix(Form),
    {Own, Other} = case Cdd of
                       "2.1.1" -> {D31, D4};
                       _ -> {D4, D31}
                   end,
    put(form, Form),
    put(cdd4, maps:get(cdd, O)),
    seed(maps:get(seed, O), Base),
    use(Own),
    Val = Builder(),
    Bytes = case ?PDU:encode(?ROOT, Val) of
                {ok, B} -> B;
                E -> throw({check, "~ts: Erlang cannot encode the value: ~tP", [Name, E, 30]})
            end,
    Dec = roundtrip(Name, Own, Bytes),
    Jer = jer(Name, Dec),
    jer_roundtrip(Name, Jer, Bytes),
    %% The other 4.x edition: the same value, the same bytes?
    Cross = case Cdd of
                "2.1.1" -> na;
                _ ->
                    seed(maps:get(seed, O), Base),
                    use(DX),
                    case ?PDU:encode(?ROOT, Builder()) of
                        {ok, Bytes} -> same;
                        {ok, BX} -> throw({check, "~ts: V~ts gives other bytes than V~ts: ~ts vs ~ts",
                                           [Name, maps:get(cdd, DX), Cdd, hex(BX), hex(Bytes)]});
                        EX -> throw({check, "~ts: V~ts cannot encode it: ~tP", [Name, maps:get(cdd, DX), EX, 20]})
                    end
            end,
    %% The other dialect's reading of the same bytes.
    use(Own),
    OwnCanon = canon(Dec),
    use(Other),
    OtherRes = case catch ?PDU:decode(?ROOT, Bytes) of
                   {ok, V2} ->
                       Same = canon(V2) =:= OwnCanon,
                       case catch ?PDU:encode(?ROOT, V2) of
                           {ok, Bytes} when Same -> {same, V2};
                           {ok, Bytes} -> {different, V2};
                           {ok, BO} -> {lossy, V2, io_lib:format("its re-encoding has ~b bytes~ts", [byte_size(BO),
                                                 if BO =:= Bytes -> ""; true -> ", not these" end])};
                           Err -> {lossy, V2, "it cannot re-encode the value: " ++ reason(Err)}
                       end;
                   Err -> {error, reason(Err)}
               end,
    OtherJer = case OtherRes of
                   {different, VO} -> jer(Name, VO);
                   {same, VO} -> jer(Name, VO);
                   _ -> none
               end,
    OtherCanon = case OtherRes of
                     {error, _} -> none;
                     _ -> canon(element(2, OtherRes))
                 end,
    Diffs = case OtherRes of
                {different, _} -> diffs(OwnCanon, OtherCanon);
                {lossy, _, _} -> diffs(OwnCanon, OtherCanon);
                _ -> []
            end,
    use(Own),
    {Path, R1, R2} = case Diffs of
                         [{P1, X1, Y1} | _] -> {P1, X1, Y1};
                         [] -> {"", "", ""}
                     end,
    Note = case OtherRes of
               {lossy, _, Why} -> lists:flatten(Why);
               {error, Why} -> Why;
               _ -> ""
           end,
    Out = maps:get(out, O),
    ok = file:write_file(filename:join(Out, Name ++ ".uper"), Bytes),
    ok = file:write_file(filename:join(Out, Name ++ ".jer.json"), [Jer, $\n]),
    OtherCdd = maps:get(cdd, Other),
    [ok = file:write_file(filename:join(Out, Name ++ ".as-" ++ OtherCdd ++ ".jer.json"), [OtherJer, $\n])
     || OtherJer =/= none],
    [ok = file:write_file(filename:join(Out, Name ++ ".diff.txt"),
                          [io_lib:format("# ~ts (CDD V~ts) read as CDD V~ts: ~p; path<TAB>V~ts<TAB>V~ts~n",
                                         [Name, Cdd, OtherCdd, element(1, OtherRes), Cdd, OtherCdd])
                           | [[P, $\t, X, $\t, Y, $\n] || {P, X, Y} <- Diffs]]) || Diffs =/= []],
    Class = element(1, OtherRes),
    Row = #{name => Name, cdd => Cdd, form => Form, cross => Cross,
            ambiguous => case Class of different -> yes; _ -> no end, other => Class,
            other_cdd => OtherCdd, objects => count_objects(Dec), bytes => byte_size(Bytes),
            path => Path, own => R1, other_reading => R2, note => Note, ndiff => length(Diffs)},
    [io:format(standard_error, "~ts: ~b bytes, other dialect (V~ts): ~p ~ts~n",
               [Name, byte_size(Bytes), OtherCdd, Class, Path]) || maps:get(verbose, O)],
    Row.

form_suffix(without_bit) -> "-nobit";
form_suffix(with_bit) -> "-extbit".

form_name(without_bit) -> "without-extension-bit";
form_name(with_bit) -> "with-extension-bit".

roundtrip(Name, D, Bytes) ->
    case catch ?PDU:decode(?ROOT, Bytes) of
        {ok, V} ->
            case catch ?PDU:encode(?ROOT, V) of
                {ok, Bytes} -> V;
                Other -> throw({check, "~ts: V~ts decode + re-encode differs: ~tP", [Name, maps:get(cdd, D), Other, 20]})
            end;
        Err -> throw({check, "~ts: V~ts cannot decode its own encoding: ~ts", [Name, maps:get(cdd, D), reason(Err)]})
    end.

count_objects(V) ->
    {_, _, {_, _, Cs}} = V,
    lists:sum([length(element(3, Data)) || {_, 5, Data} <- Cs]).

%%---------------------------------------------------------------------------
%% JER (of the loaded dialect). OTP's JER back end writes every part; two fix-ups:
%% - containerData (an open type with a table constraint, which OTP 25's JER cannot
%%   encode): each container is JER-encoded as its actual type by its own module
%%   and put in place of the open type (X.697: an open type is encoded as the JER
%%   encoding of the actual value).
%% - MatrixIncludedComponents ::= BIT STRING {...} (SIZE(13,...)): Erlang decodes a
%%   named bit string as a list of names; OTP's JER writes such a list with its
%%   trailing 0 bits removed ({"value":"C0","length":2}), against the size
%%   constraint (the value has 13 bits, as in UPER). The value is passed to OTP as
%%   a 13-bit bitstring instead, which it writes with "length":13.

container_type(1) -> {'CPM-OriginatingStationContainers', 'OriginatingVehicleContainer'};
container_type(2) -> {'CPM-OriginatingStationContainers', 'OriginatingRsuContainer'};
container_type(3) -> {'CPM-SensorInformationContainer', 'SensorInformationContainer'};
container_type(4) -> {'CPM-PerceptionRegionContainer', 'PerceptionRegionContainer'};
container_type(5) -> {'CPM-PerceivedObjectContainer', 'PerceivedObjectContainer'}.

jer(Name, V0) ->
    V = fix_bits(V0),
    {'CollectivePerceptionMessage', H, {'CpmPayload', M, Cs}} = V,
    Marks = [{iolist_to_binary(io_lib:format("@@container-~b@@", [I])), C} || {I, C} <- enum(Cs)],
    Outer = {'CollectivePerceptionMessage', H,
             {'CpmPayload', M, [{'WrappedCpmContainer', Id, Mark} || {Mark, {_, Id, _}} <- Marks]}},
    OuterTerm = jer_term(Name, ?PDU, ?ROOT, Outer),
    Inner = maps:from_list([{Mark, begin {Mod, T} = container_type(Id), jer_term(Name, Mod, T, Data) end}
                            || {Mark, {_, Id, Data}} <- Marks]),
    cpm_json:encode(subst(OuterTerm, Inner)).

jer_term(Name, Mod, Type, Val) ->
    case catch Mod:jer_encode(Type, Val) of
        {ok, Text} -> cpm_json:decode(Text, []);
        E -> throw({check, "~ts: OTP's JER cannot encode ~p: ~tP", [Name, Type, E, 20]})
    end.

subst(B, Inner) when is_binary(B) -> maps:get(B, Inner, B);
subst([{}], _) -> [{}];
subst(L, Inner) when is_list(L) -> [subst(E, Inner) || E <- L];
subst({K, V}, Inner) -> {K, subst(V, Inner)};
subst(X, _) -> X.

enum(L) -> lists:zip(lists:seq(0, length(L) - 1), L).

%% 'LowerTriangularPositiveSemidefiniteMatrix'{componentsIncludedIntheMatrix = [names]}
fix_bits({'LowerTriangularPositiveSemidefiniteMatrix', Bits, Cols}) ->
    {'LowerTriangularPositiveSemidefiniteMatrix', matrix_bits(Bits), fix_bits(Cols)};
fix_bits(T) when is_tuple(T) -> list_to_tuple([fix_bits(E) || E <- tuple_to_list(T)]);
fix_bits(L) when is_list(L) -> [fix_bits(E) || E <- L];
fix_bits(X) -> X.

matrix_names() ->
    [xPosition, yPosition, zPosition, xVelocityOrVelocityMagnitude, yVelocityOrVelocityDirection,
     zSpeed, xAccelOrAccelMagnitude, yAccelOrAccelDirection, zAcceleration, zAngle, yAngle, xAngle,
     zAngularVelocity].

matrix_bits(B) when is_bitstring(B), bit_size(B) >= 13 -> B;
matrix_bits(B) when is_bitstring(B) -> <<B/bitstring, 0:(13 - bit_size(B))>>;
matrix_bits(Names) when is_list(Names) ->
    Pos = [case N of
               {bit, P} -> P;
               _ -> index(N, matrix_names()) - 1
           end || N <- Names],
    Len = max(13, lists:max([-1 | Pos]) + 1),
    << <<(case lists:member(I, Pos) of true -> 1; false -> 0 end):1>> || I <- lists:seq(0, Len - 1) >>.

index(X, L) -> index(X, L, 1).
index(X, [X | _], I) -> I;
index(X, [_ | T], I) -> index(X, T, I + 1).

%% OTP's jer_decode of each part must give back a value with the same bytes.
jer_roundtrip(Name, Jer, Bytes) ->
    T = cpm_json:decode(Jer, []),
    {_, Payload} = lists:keyfind(<<"payload">>, 1, T),
    {_, Cs} = lists:keyfind(<<"cpmContainers">>, 1, Payload),
    Marks = [{I, C} || {I, C} <- enum(Cs)],
    Outer = [{K, case K of
                     <<"payload">> ->
                         [{PK, case PK of
                                   <<"cpmContainers">> ->
                                       [[{<<"containerId">>, Id}, {<<"containerData">>, <<"x">>}]
                                        || {_, C} <- Marks, {_, Id} <- [lists:keyfind(<<"containerId">>, 1, C)]];
                                   _ -> PV
                               end} || {PK, PV} <- Payload];
                     _ -> V
                 end} || {K, V} <- T],
    {ok, OV} = ok_or_check(Name, ?PDU:jer_decode(?ROOT, cpm_json:encode(Outer))),
    Datas = [begin
                 {_, Id} = lists:keyfind(<<"containerId">>, 1, C),
                 {_, DJ} = lists:keyfind(<<"containerData">>, 1, C),
                 {Mod, Ty} = container_type(Id),
                 {ok, DV} = ok_or_check(Name, Mod:jer_decode(Ty, cpm_json:encode(DJ))),
                 DV
             end || {_, C} <- Marks],
    {'CollectivePerceptionMessage', H, {'CpmPayload', M, Ws}} = OV,
    Back = {'CollectivePerceptionMessage', H,
            {'CpmPayload', M, [{'WrappedCpmContainer', Id, DV} || {{_, Id, _}, DV} <- lists:zip(Ws, Datas)]}},
    case ?PDU:encode(?ROOT, Back) of
        {ok, Bytes} -> ok;
        Other -> throw({check, "~ts: the JER does not decode back to the same bytes: ~tP", [Name, Other, 20]})
    end.

ok_or_check(_, {ok, V}) -> {ok, V};
ok_or_check(Name, E) -> throw({check, "~ts: OTP's jer_decode fails on the JER: ~tP", [Name, E, 20]}).

%%---------------------------------------------------------------------------
%% Comparing two decodings of the same bytes (one per dialect). canon/1 turns a
%% value of the loaded dialect into a tree of numbers, walking the type
%% information the generated modules export for JER (typeinfo_T/0): SEQUENCE
%% -> {seq, [{Member, Canon | absent}]}, CHOICE -> {choice, Alt, Canon}, SEQUENCE
%% OF -> list, INTEGER (named numbers too) and ENUMERATED -> {n, Number, Name or
%% none}, BIT STRING -> {bits, [set bit positions], length or none}, other leaves
%% as they are. The dialects name some members differently (RadialShape,
%% RectangularShape) and type the VRU sub-profiles differently (ENUMERATED vs
%% INTEGER), so diffs/2 compares the trees by position, numbers by value, and
%% names the path with the members of the first tree (the vector's own dialect).

canon(V) -> canon(?PDU:typeinfo_CollectivePerceptionMessage(), V).

canon({typeinfo, {M, F}}, V) -> canon(M:F(), V);
canon({sequence, 'WrappedCpmContainer', _, _}, {'WrappedCpmContainer', Id, Data}) ->
    {Mod, Type} = container_type(Id),
    TI = Mod:(list_to_atom("typeinfo_" ++ atom_to_list(Type)))(),
    {seq, [{"containerId", {n, Id, none}}, {"containerData", canon(TI, Data)}]};
canon({sequence, _Name, _Arity, Comps}, V) ->
    {seq, [{binary_to_list(N), case X of
                                   asn1_NOVALUE -> absent;
                                   _ -> canon(T, X)
                               end} || {{N, T, _}, X} <- lists:zip(Comps, tl(tuple_to_list(V)))]};
canon({choice, Map}, {Alt, X}) ->
    {choice, atom_to_list(Alt), canon(maps:get(atom_to_binary(Alt, utf8), Map), X)};
canon({sof, T}, L) -> [canon(T, E) || E <- L];
canon({'INTEGER_NNL', NNL}, V) -> named(V, NNL);
canon({{'INTEGER_NNL', NNL}, _}, V) -> named(V, NNL);
canon({'ENUMERATED', Map}, V) -> {n, maps:get(V, Map, V), V};
canon({{'ENUMERATED', Map}, _}, V) -> {n, maps:get(V, Map, V), V};
canon({'ENUMERATED_EXT', Map}, V) -> {n, maps:get(V, Map, V), V};
canon({{'ENUMERATED_EXT', Map}, _}, V) -> {n, maps:get(V, Map, V), V};
canon('INTEGER', V) -> {n, V, none};
canon({'INTEGER', _}, V) -> {n, V, none};
canon({bit_string_nnl, NNL}, V) -> bits(V, NNL, none);
canon({{bit_string_nnl, NNL}, Len}, V) -> bits(V, NNL, Len);
canon(_, V) -> V.

named(V, NNL) when is_atom(V) ->
    {_, N} = lists:keyfind(V, 1, NNL),
    {n, N, V};
named(V, NNL) ->
    case lists:keyfind(V, 2, NNL) of
        {Name, V} -> {n, V, Name};
        false -> {n, V, none}
    end.

%% Trailing 0 bits carry no meaning in a named bit string (X.680 22.7).
bits(V, NNL, Len) when is_list(V) ->
    {bits, lists:sort([case B of {bit, P} -> P; _ -> element(2, lists:keyfind(B, 1, NNL)) end || B <- V]), Len};
bits(V, _, Len) when is_bitstring(V) ->
    {bits, [I || {I, 1} <- lists:zip(lists:seq(0, bit_size(V) - 1), [B || <<B:1>> <= V])], Len}.

%% [{Path, OwnReading, OtherReading}] of the leaves (or the smallest subtrees
%% whose shape differs) that differ.
diffs(A, B) -> lists:reverse(diff(A, B, "", [])).

diff({seq, FA}, {seq, FB}, P, Acc) when length(FA) =:= length(FB) ->
    lists:foldl(fun({{N, X}, {_, Y}}, Ac) -> diff(X, Y, join(P, N), Ac) end, Acc, lists:zip(FA, FB));
diff({choice, Alt, X}, {choice, Alt, Y}, P, Acc) -> diff(X, Y, join(P, Alt), Acc);
diff({n, N, _}, {n, N, _}, _, Acc) -> Acc;
diff({bits, S, _}, {bits, S, _}, _, Acc) -> Acc;
diff(A, B, P, Acc) when is_list(A), is_list(B), length(A) =:= length(B) ->
    lists:foldl(fun({I, {X, Y}}, Ac) -> diff(X, Y, P ++ "[" ++ integer_to_list(I) ++ "]", Ac) end,
                Acc, enum(lists:zip(A, B)));
diff(A, A, _, Acc) -> Acc;
diff(A, B, P, Acc) -> [{P, show(A), show(B)} | Acc].

join("", F) -> F;
join(P, F) -> P ++ "." ++ F.

%% A reading: "motorcycle (2)", "51", "{pedestrian: 1}", "absent", ...
show({n, N, none}) -> integer_to_list(N);
show({n, N, Name}) -> lists:flatten(io_lib:format("~ts (~p)", [Name, N]));
show({bits, S, _}) -> lists:flatten(io_lib:format("bits ~w", [S]));
show({seq, Fs}) -> "{" ++ lists:join(", ", [N ++ ": " ++ show(X) || {N, X} <- Fs, X =/= absent]) ++ "}";
show({choice, Alt, X}) -> "{" ++ Alt ++ ": " ++ show(X) ++ "}";
show(absent) -> "absent";
show(L) when is_list(L) -> "[" ++ lists:join(", ", [show(E) || E <- L]) ++ "]";
show(X) -> lists:flatten(io_lib:format("~w", [X])).

%%---------------------------------------------------------------------------
%% Deterministic pseudo-random numbers: a 64-bit LCG (Knuth's MMIX constants),
%% seeded from --seed and the vector's base name (FNV-1a), the same on any OTP.

seed(Seed, Name) ->
    H = lists:foldl(fun(C, A) -> ((A bxor C) * 16#100000001b3) band 16#ffffffffffffffff end,
                    16#cbf29ce484222325, Name ++ [0 | integer_to_list(Seed)]),
    put(rng, H).

rnd(N) ->
    S = (get(rng) * 6364136223846793005 + 1442695040888963407) band 16#ffffffffffffffff,
    put(rng, S),
    (S bsr 33) rem N.

rnd(Lo, Hi) -> Lo + rnd(Hi - Lo + 1).

pick(L) -> lists:nth(rnd(length(L)) + 1, L).

%%---------------------------------------------------------------------------
%% Values. r(Record, #{field => value}) builds a record of the loaded dialect by
%% field name (an unknown field or a missing mandatory one stops the run), so
%% the vectors use the member names of the dialect's modules.

r(Name, Fields) ->
    Recs = get(recs),
    Layout = case maps:find(Name, Recs) of
                 {ok, L} -> L;
                 error -> throw({check, "no record ~p in the CDD V~ts modules", [Name, get(cdd)]})
             end,
    [throw({check, "~p has no field ~p in CDD V~ts", [Name, F, get(cdd)]})
     || F <- maps:keys(Fields), not lists:keymember(F, 1, Layout)],
    list_to_tuple([Name | [case maps:find(F, Fields) of
                               {ok, V} -> V;
                               error when K =:= optional -> asn1_NOVALUE;
                               error -> throw({check, "~p.~p is mandatory", [Name, F]})
                           end || {F, K} <- Layout]]).

cpm(StationId, Containers) ->
    r('CollectivePerceptionMessage',
      #{header => r('ItsPduHeader', #{protocolVersion => 2, messageId => cpm, stationId => StationId}),
        payload => r('CpmPayload',
                     #{managementContainer =>
                           r('ManagementContainer',
                             #{referenceTime => 757382400000 + rnd(1000000),
                               referencePosition =>
                                   r('ReferencePosition',
                                     #{latitude => 481234567 + rnd(100000), longitude => 115678901 + rnd(100000),
                                       positionConfidenceEllipse =>
                                           r('PosConfidenceEllipse', #{semiMajorConfidence => rnd(1, 4094),
                                                                       semiMinorConfidence => rnd(1, 4094),
                                                                       semiMajorOrientation => rnd(0, 3600)}),
                                       altitude => r('Altitude', #{altitudeValue => rnd(0, 80000),
                                                                   altitudeConfidence => 'alt-001-00'})})}),
                       cpmContainers => [r('WrappedCpmContainer', #{containerId => Id, containerData => D})
                                         || {Id, D} <- Containers]})}).

vehicle_container() ->
    {1, r('OriginatingVehicleContainer',
          #{orientationAngle => r('Wgs84Angle', #{value => rnd(0, 3599), confidence => rnd(1, 125)})})}.

objects(Objs) -> {5, r('PerceivedObjectContainer', #{numberOfPerceivedObjects => length(Objs), perceivedObjects => Objs})}.

coord() -> r('CartesianCoordinateWithConfidence', #{value => rnd(-131072, 131071), confidence => rnd(1, 4096)}).

%% A perceived object with the given classification list (or none) and extra fields.
po(Id, Classes, Extra) ->
    Base = #{objectId => Id, measurementDeltaTime => rnd(-2048, 2047),
             position => r('CartesianPosition3dWithConfidence', #{xCoordinate => coord(), yCoordinate => coord()})},
    WithClass = case Classes of
                    [] -> Base;
                    _ -> Base#{classification => [r('ObjectClassWithConfidence', #{objectClass => C, confidence => Conf})
                                                  || {C, Conf} <- Classes]}
                end,
    r('PerceivedObject', maps:merge(WithClass, Extra)).

velocity() ->
    {cartesianVelocity, r('VelocityCartesian',
                          #{xVelocity => r('VelocityComponent', #{value => rnd(-16383, 16383), confidence => rnd(1, 127)}),
                            yVelocity => r('VelocityComponent', #{value => rnd(-16383, 16383), confidence => rnd(1, 127)})})}.

dims() ->
    #{objectDimensionX => r('ObjectDimension', #{value => rnd(1, 256), confidence => rnd(1, 32)}),
      objectDimensionY => r('ObjectDimension', #{value => rnd(1, 256), confidence => rnd(1, 32)})}.

%% Sub-profiles: named values, by code (4.x names; an unnamed code is an integer).
ped(N) -> {vruSubClass, {pedestrian, sub(N, [unavailable, 'ordinary-pedestrian', 'road-worker', 'first-responder'])}}.
bike(N) -> {vruSubClass, {bicyclistAndLightVruVehicle,
                          sub(N, [unavailable, bicyclist, 'wheelchair-user', 'horse-and-rider', rollerskater,
                                  'e-scooter', 'personal-transporter', pedelec, 'speed-pedelec', roadbike,
                                  childrensbike] ++ [racebike || get(cdd) =:= "2.4.1"])}}.
moto(N) -> {vruSubClass, {motorcyclist, sub(N, [unavailable, moped, motorcycle, 'motorcycle-and-sidecar-right',
                                                'motorcycle-and-sidecar-left'])}}.
animal(N) -> {vruSubClass, {animal, sub(N, [unavailable, 'wild-animal', 'farm-animal', 'service-animal'])}}.
vehicle(T) -> {vehicleSubClass, T}.

sub(N, Names) when N < length(Names) -> lists:nth(N + 1, Names);
sub(N, _) -> N.

%% A random class (4.x codes) and confidence.
random_class() ->
    case rnd(5) of
        0 -> ped(rnd(0, 3));
        1 -> bike(rnd(0, 10));
        2 -> moto(rnd(0, 4));
        3 -> animal(rnd(0, 3));
        4 -> vehicle(pick([unknown, passengerCar, bus, lightTruck, heavyTruck, trailer, specialVehicle, tram,
                           agricultural]))
    end.

random_object(Id) ->
    NC = rnd(0, 3),
    Extra0 = case rnd(2) of 0 -> #{}; 1 -> #{velocity => velocity()} end,
    Extra1 = case rnd(2) of 0 -> Extra0; 1 -> maps:merge(Extra0, dims()) end,
    Extra = case rnd(3) of 0 -> Extra1#{objectAge => rnd(0, 2047)}; _ -> Extra1 end,
    po(Id, [{random_class(), rnd(1, 101)} || _ <- lists:seq(1, NC)], Extra).

%% A lower triangular correlation matrix over the components Names (N of them):
%% N-1 columns, column k has N-1-k cells.
matrix(Names) ->
    N = length(Names),
    r('LowerTriangularPositiveSemidefiniteMatrix',
      #{componentsIncludedIntheMatrix => matrix_bits(Names),
        matrix => [[rnd(-100, 101) || _ <- lists:seq(1, N - 1 - K)] || K <- lists:seq(0, N - 2)]}).

pos3(X, Y) -> r('CartesianPosition3d', #{xCoordinate => X, yCoordinate => Y}).

%% Sensor information with a RadialShape and a RectangularShape (4.x member
%% names: horizontalOpeningAngleStart/End, shapeReferencePoint) and the others.
sensors() ->
    {3, [r('SensorInformation',
           #{sensorId => 1, sensorType => radar, shadowingApplies => true, perceptionRegionConfidence => 90,
             perceptionRegionShape =>
                 {radial, r('RadialShape', #{shapeReferencePoint => pos3(150, -40), range => 2000,
                                             horizontalOpeningAngleStart => 3300, horizontalOpeningAngleEnd => 300,
                                             verticalOpeningAngleStart => 3500, verticalOpeningAngleEnd => 100})}}),
         r('SensorInformation',
           #{sensorId => 2, sensorType => lidar, shadowingApplies => false,
             perceptionRegionShape =>
                 {radial, r('RadialShape', #{range => 1200, horizontalOpeningAngleStart => 0,
                                             horizontalOpeningAngleEnd => 3601})}}),
         r('SensorInformation',
           #{sensorId => 3, sensorType => monovideo, shadowingApplies => true,
             perceptionRegionShape =>
                 {rectangular, r('RectangularShape', #{shapeReferencePoint => pos3(-200, 350), semiLength => 800,
                                                       semiBreadth => 250, orientation => 900, height => 40})}}),
         r('SensorInformation',
           #{sensorId => 4, sensorType => ultrasonic, shadowingApplies => false,
             perceptionRegionShape => {rectangular, r('RectangularShape', #{semiLength => 30, semiBreadth => 20})}}),
         r('SensorInformation',
           #{sensorId => 5, sensorType => stereovision, shadowingApplies => true,
             perceptionRegionShape =>
                 {elliptical, r('EllipticalShape', #{semiMajorAxisLength => 600, semiMinorAxisLength => 300,
                                                     orientation => 450})}}),
         r('SensorInformation',
           #{sensorId => 6, sensorType => itsAggregation, shadowingApplies => false,
             perceptionRegionShape =>
                 {polygonal, r('PolygonalShape', #{polygon => [pos3(0, 0), pos3(500, 0), pos3(500, 500),
                                                               pos3(0, 500)]})}}),
         r('SensorInformation',
           #{sensorId => 7, sensorType => lidar, shadowingApplies => true,
             perceptionRegionShape =>
                 {radialShapes, r('RadialShapes',
                                  #{refPointId => 0, xCoordinate => -100, yCoordinate => 1000,
                                    radialShapesList =>
                                        [r('RadialShapeDetails', #{range => 900, horizontalOpeningAngleStart => 100,
                                                                   horizontalOpeningAngleEnd => 800}),
                                         r('RadialShapeDetails', #{range => 400, horizontalOpeningAngleStart => 2000,
                                                                   horizontalOpeningAngleEnd => 2500,
                                                                   verticalOpeningAngleStart => 10,
                                                                   verticalOpeningAngleEnd => 200})]})}})]}.

region() ->
    {4, [r('PerceptionRegion',
           #{measurementDeltaTime => -100, perceptionRegionConfidence => 75, shadowingApplies => true,
             perceptionRegionShape =>
                 {radial, r('RadialShape', #{range => 1500, horizontalOpeningAngleStart => 450,
                                             horizontalOpeningAngleEnd => 1350})},
             sensorIdList => [1, 2], numberOfPerceivedObjects => 2, perceivedObjectIds => [7, 8]})]}.

%%---------------------------------------------------------------------------
%% The vectors: {BaseName, CddEdition, Builder}. Builders run with the dialect's
%% modules loaded and the generator seeded from the base name.

specs(Cdd4) ->
    [{"cdd4-pedestrian", Cdd4,
      fun() -> cpm(1001, [vehicle_container(), objects([po(1, [{ped(1), 100}], #{})])]) end},
     {"cdd4-pedestrian-unavailable", Cdd4,
      fun() -> cpm(1002, [objects([po(1, [{ped(0), 100}], #{})])]) end},
     {"cdd4-bicyclists", Cdd4,
      fun() -> cpm(1003, [objects([po(I, [{bike(C), rnd(1, 101)}], #{velocity => velocity()})
                                   || {I, C} <- [{1, 9}, {2, 10}, {3, 11}, {4, 7}, {5, 0}]])]) end},
     {"cdd4-bicyclist-roadbike", Cdd4,
      fun() -> cpm(1004, [objects([po(1, [{bike(9), 80}], #{})])]) end},
     {"cdd4-bicyclist-childrensbike", Cdd4,
      fun() -> cpm(1005, [objects([po(1, [{bike(10), 80}], #{})])]) end},
     {"cdd4-bicyclist-racebike", Cdd4,
      fun() -> cpm(1006, [objects([po(1, [{bike(11), 80}], #{})])]) end},
     {"cdd4-motorcyclist-101", Cdd4,
      fun() -> cpm(1007, [objects([po(1, [{moto(2), 101}], #{})])]) end},
     {"cdd4-animal", Cdd4,
      fun() -> cpm(1008, [objects([po(1, [{animal(3), 77}], dims())])]) end},
     {"cdd4-vehicle", Cdd4,
      fun() -> cpm(1009, [vehicle_container(),
                          objects([po(1, [{vehicle(passengerCar), 95}], maps:merge(dims(), #{velocity => velocity()})),
                                   po(2, [{vehicle(agricultural), 60}, {vehicle(heavyTruck), 30}], #{})])]) end},
     {"cdd4-all-classes", Cdd4,
      fun() -> cpm(1010, [objects([po(9, [{ped(2), 40}, {bike(9), 20}, {moto(4), 15}, {animal(1), 10},
                                          {vehicle(tram), 5}], #{objectAge => 1500})])]) end},
     {"cdd4-matrices", Cdd4,
      fun() -> cpm(1011, [objects(
                            [po(1, [{ped(1), 90}],
                                #{velocity => velocity(),
                                  lowerTriangularCorrelationMatrices =>
                                      [matrix([xPosition, yPosition, xVelocityOrVelocityMagnitude,
                                               yVelocityOrVelocityDirection]),
                                       matrix([zPosition, zSpeed])]}),
                             po(2, [],
                                #{lowerTriangularCorrelationMatrices =>
                                      [matrix(matrix_names())]}),
                             po(3, [{vehicle(bus), 70}],
                                #{lowerTriangularCorrelationMatrices =>
                                      [matrix([xPosition, yPosition, zPosition, zAngle, yAngle, xAngle]),
                                       matrix([xAccelOrAccelMagnitude, yAccelOrAccelDirection, zAcceleration]),
                                       matrix([xPosition, zAngularVelocity]),
                                       matrix([yPosition, zSpeed, zAngularVelocity])]})])]) end},
     {"cdd4-sensor-shapes", Cdd4,
      fun() -> cpm(1012, [vehicle_container(), sensors(), region(),
                          objects([po(7, [{vehicle(passengerCar), 99}], #{sensorIdList => [1, 3]}),
                                   po(8, [{ped(3), 55}], #{sensorIdList => [2]})])]) end}]
    ++ [{"cdd4-objects-" ++ integer_to_list(N), Cdd4,
         fun() -> cpm(2000 + N, [vehicle_container(), objects([random_object(I) || I <- lists:seq(1, N)])]) end}
        || N <- [1, 2, 16, 128]]
    ++ [{"cdd4-ambiguous-motorcyclist-101", Cdd4, fun ambiguous_motorcyclist/0},
        {"cdd4-ambiguous-roadbike", Cdd4,
         fun() -> cpm(3002, [vehicle_container(), objects([po(4, [{bike(9), 64}], #{velocity => velocity()})])]) end},
        {"cdd31-mirror-motorcyclist-moped", "2.1.1", fun mirror_motorcyclist/0},
        {"cdd31-mirror-bicyclist-max", "2.1.1",
         fun() -> cpm(3004, [objects([po(5, [{{vruSubClass, {bicyclistAndLightVruVehicle, max}}, 64}], #{})])]) end}].

%% A 4.x motorcyclist `motorcycle` with confidence 101 as the last bits of the
%% perceived object container: CDD 3.1 reads the sub-profile in 3 bits, so one bit
%% is left at the end of the container, which the padding of the open type
%% absorbs when the container's length in bits is not 8k+1. The first of these
%% candidates that CDD 3.1 decodes completely (checked by make_vector) is used; the
%% candidates differ only in fields before the classification.
ambiguous_motorcyclist() ->
    Cands = [#{}, #{objectPerceptionQuality => 9}, #{objectAge => 300},
             #{objectPerceptionQuality => 9, objectAge => 300}],
    Seed = get(rng),
    pick_first(fun(Extra) ->
                       put(rng, Seed),
                       cpm(3001, [vehicle_container(), objects([po(3, [{moto(2), 101}], Extra)])])
               end, Cands, "2.1.1").

%% The mirror: a CDD 3.1 motorcyclist `moped` (3 bits) with confidence 50 as the
%% last bits of the container; CDD 4.x reads 4 bits (motorcycle) and takes one
%% padding bit into the confidence (99) when the container has a spare bit.
mirror_motorcyclist() ->
    Cands = [#{}, #{objectPerceptionQuality => 9}, #{objectAge => 300},
             #{objectPerceptionQuality => 9, objectAge => 300}],
    Seed = get(rng),
    pick_first(fun(Extra) ->
                       put(rng, Seed),
                       cpm(3003, [vehicle_container(), objects([po(6, [{{vruSubClass, {motorcyclist, moped}}, 50}], Extra)])])
               end, Cands, other4).

%% The first candidate whose bytes decode completely, to other values, in the
%% other dialect (switching modules for the test and back).
pick_first(Build, [C | Rest], Other) ->
    V = Build(C),
    Own = get(loaded), Recs = get(recs), Cdd = get(cdd),
    {ok, B} = ?PDU:encode(?ROOT, V),
    {ok, Dec} = ?PDU:decode(?ROOT, B),
    OwnCanon = canon(Dec),
    OtherD = case Other of
                 "2.1.1" -> get({dialect, "2.1.1", get(form)});
                 other4 -> get({dialect, get(cdd4), get(form)})
             end,
    use(OtherD),
    Ok = case catch ?PDU:decode(?ROOT, B) of
             {ok, V2} -> canon(V2) =/= OwnCanon andalso ?PDU:encode(?ROOT, V2) =:= {ok, B};
             _ -> false
         end,
    reload(Own, Recs, Cdd),
    case Ok orelse Rest =:= [] of
        true -> V;
        false -> pick_first(Build, Rest, Other)
    end.

reload(Dir, Recs, Cdd) ->
    use(#{dir => Dir, recs => Recs, cdd => Cdd}).

%%---------------------------------------------------------------------------
%% Manifest and oracle

write_manifest(Out, Rows) ->
    H = ["name", "cdd", "containers", "ambiguous", "other", "objects", "bytes", "first_difference",
         "own_reading", "other_reading", "differences", "note"],
    Lines = [lists:join($\t, H) |
             [lists:join($\t, [N, C, form_name(F), atom_to_list(A), atom_to_list(Cl) ++ "@" ++ OC,
                               integer_to_list(Ob), integer_to_list(By), P, tsv(R1), tsv(R2), integer_to_list(ND),
                               tsv(No)])
              || #{name := N, cdd := C, form := F, ambiguous := A, other := Cl, other_cdd := OC,
                   objects := Ob, bytes := By, path := P, own := R1, other_reading := R2, note := No,
                   ndiff := ND} <- Rows]],
    ok = file:write_file(filename:join(Out, "MANIFEST.tsv"), [lists:join($\n, Lines), $\n]).

tsv(S) -> [case C of $\t -> $\s; $\n -> $\s; _ -> C end || C <- lists:flatten(S)].

%% cpm_oracle.escript over the written files, one run per (edition, form).
oracle(O, Rows) ->
    Groups = lists:usort([{C, F} || #{cdd := C, form := F} <- Rows]),
    Escript = os:find_executable("escript"),
    Res = [begin
               Files = [filename:join(maps:get(out, O), N ++ ".uper") || #{name := N, cdd := C2, form := F2} <- Rows,
                                                                        C2 =:= C, F2 =:= F],
               CddDir = case C of
                            "2.1.1" -> maps:get(cdd31_dir, O);
                            _ -> maps:get(cdd_dir, O)
                        end,
               Args = ["--asn-dir", maps:get(asn_dir, O), "--version", "v2", "--cdd", C,
                       "--cpm-containers-length", form_name(F), "--work-dir", maps:get(work_dir, O)]
                      ++ case CddDir of undefined -> []; _ -> ["--cdd-dir", CddDir] end ++ Files,
               Port = open_port({spawn_executable, Escript},
                                [{args, [filename:join(script_dir(), "cpm_oracle.escript") | Args]},
                                 exit_status, stderr_to_stdout, binary, {line, 100000}]),
               {Status, Last} = collect(Port, <<>>),
               io:format("oracle (CDD V~ts, ~ts): ~ts~n", [C, form_name(F), Last]),
               Status
           end || {C, F} <- Groups],
    case lists:all(fun(S) -> S =:= 0 end, Res) of
        true -> 0;
        false ->
            io:format(standard_error, "make_cdd4_vectors: cpm_oracle.escript failed on some vectors~n", []),
            1
    end.

%% The oracle's output: lines other than "ok FILE" go to stderr; returns the
%% exit status and the last line ("N passed, M failed").
collect(Port, Last) ->
    receive
        {Port, {data, {eol, L}}} ->
            [io:format(standard_error, "  ~ts~n", [L]) || binary:match(L, <<"ok ">>) =:= nomatch],
            collect(Port, L);
        {Port, {data, {noeol, _}}} -> collect(Port, Last);
        {Port, {exit_status, S}} -> {S, Last}
    after 900000 -> {timeout, Last}
    end.

reason({error, {asn1, {Reason, [{M, F, A, Info} | _]}}}) ->
    Arity = if is_list(A) -> length(A); true -> A end,
    one_line(io_lib:format("~tP in ~tp:~tp/~b line ~p",
                           [Reason, 8, M, F, Arity, proplists:get_value(line, Info, unknown)]));
reason({error, {asn1, Reason}}) -> one_line(io_lib:format("~tP", [Reason, 10]));
reason({'EXIT', Reason}) -> one_line(io_lib:format("crash: ~tP", [Reason, 10]));
reason(Other) -> one_line(io_lib:format("~tP", [Other, 10])).

one_line(Chars) ->
    re:replace(Chars, "\\s*\\n\\s*", " ", [global, unicode, {return, list}]).

hex(Bin) -> [io_lib:format("~2.16.0b", [B]) || <<B>> <= Bin].
