%% cpm_asn1_prep - prepares and compiles (cached) Erlang/OTP asn1 codecs of the
%% ETSI CPM modules. Shared by cpm_oracle.escript and make_cdd4_vectors.escript,
%% which compile this file when they start (it is not part of the C++ build).
%%
%% prepare(Opts) -> Dir with the compiled modules (add it to the code path).
%% Opts (map):
%%   asn_dir    the directory holding the .asn modules of the version, or one with
%%              v1/ and v2/ (and for --cdd 2.2.1/2.4.1 cdd-v2.2.1/ / cdd-v2.4.1/)
%%              subdirectories, e.g. the etsi-asn1 root
%%   version    v1 | v2
%%   cdd        "2.1.1" | "2.2.1" | "2.4.1"  (v2 only; ignored for v1). The CDD
%%              edition (ETSI TS 102 894-2) the v2 CPM modules are compiled against:
%%              2.1.1 = CDD 3.1, what TS 103 324 V2.1.1 imports; 2.2.1 = CDD 4.1 and
%%              2.4.1 = CDD 4.3, which deployed stacks use (see CDD-EDITIONS.md).
%%   cdd_dir    undefined | a directory whose .asn file defining ETSI-ITS-CDD is
%%              used instead of the one found from asn_dir
%%   form       with_bit | without_bit (v2 cpmContainers length)
%%   patch      FILE | none   the patch of the CPM modules (and of CDD 3.1), e.g.
%%              erlang-modules.patch; none also disables cdd_patch
%%   cdd_patch  default | none | FILE: the patch of a 4.x CDD (default:
%%              erlang-cdd-vX.Y.Z.patch in script_dir); unused for 2.1.1
%%   rules      [uper] or [uper, jer]
%%   work_dir   cache directory; verbose: boolean; script_dir: for default patches
%%
%% Throws {fatal, Fmt, Args} when the modules cannot be prepared or compiled.
-module(cpm_asn1_prep).
-export([prepare/1, editions/0, edition/1, records/1, capture/1, hex/1]).

-define(PREP_VSN, 2).

%% {Edition, {Major, Minor} of the module OID, directory name beside v2/}
editions() ->
    [{"2.1.1", {3, 1}, "v2"}, {"2.2.1", {4, 1}, "cdd-v2.2.1"}, {"2.4.1", {4, 3}, "cdd-v2.4.1"}].

edition(E) ->
    case lists:keyfind(E, 1, editions()) of
        false -> error;
        T -> {ok, T}
    end.

prepare(O = #{asn_dir := AsnDir0, version := V, form := Form, work_dir := Work}) ->
    Cdd = case V of v1 -> none; v2 -> maps:get(cdd, O, "2.1.1") end,
    Rules = maps:get(rules, O, [uper]),
    {Sets, Replaced} = sources(AsnDir0, V, Cdd, maps:get(cdd_dir, O, undefined)),
    Patch = case maps:get(patch, O) of
                none -> <<>>;
                PF -> read(PF)
            end,
    CddPatch = case {Cdd, maps:get(patch, O), maps:get(cdd_patch, O, default)} of
                   {none, _, _} -> <<>>;
                   {"2.1.1", _, _} -> <<>>;
                   {_, none, _} -> <<>>;
                   {_, _, none} -> <<>>;
                   {_, _, default} ->
                       {ok, {_, _, Sub}} = edition(Cdd),
                       read(filename:join(maps:get(script_dir, O), "erlang-" ++ Sub ++ ".patch"));
                   {_, _, CF} -> read(CF)
               end,
    EffForm = case V of v1 -> none; v2 -> Form end,
    _ = application:load(asn1),
    {ok, Asn1Vsn} = application:get_key(asn1, vsn),
    Key = erlang:md5(term_to_binary({?PREP_VSN, V, Cdd, EffForm, Rules, Sets, Patch, CddPatch,
                                     erlang:system_info(otp_release), Asn1Vsn})),
    Name = lists:flatten(io_lib:format("~p-~ts~ts-~ts-~ts",
                                       [V, case Cdd of none -> ""; _ -> "cdd" ++ Cdd ++ "-" end,
                                        form_tag(EffForm), rules_tag(Rules), hex(binary:part(Key, 0, 6))])),
    Final = filename:join(Work, Name),
    case is_complete(Final, Key) of
        true -> Final;
        false ->
            ok = filelib:ensure_dir(filename:join(Work, "x")),
            Tmp = filename:join(Work, lists:flatten(io_lib:format(".tmp-~ts-~ts-~b",
                  [Name, os:getpid(), erlang:unique_integer([positive])]))),
            _ = file:del_dir_r(Tmp),
            ok = file:make_dir(Tmp),
            try
                build(Tmp, V, Cdd, Sets, Replaced, Patch, CddPatch, EffForm, Rules,
                      maps:get(verbose, O, false)),
                ok = file:write_file(filename:join(Tmp, "stamp"), Key),
                %% A complete entry is never removed: a parallel run may be loading
                %% modules from it. Only a stale one (a directory without this stamp)
                %% is; while it exists, no parallel rename onto it can succeed.
                case filelib:is_dir(Final) andalso not is_complete(Final, Key) of
                    true -> _ = file:del_dir_r(Final);
                    false -> ok
                end,
                case is_complete(Final, Key) orelse file:rename(Tmp, Final) of
                    true -> ok;
                    ok -> ok;
                    {error, _} = E ->
                        %% A parallel run may have put the same entry in place.
                        is_complete(Final, Key) orelse
                            throw({fatal, "cannot move ~ts to ~ts: ~p", [Tmp, Final, E]})
                end,
                Final
            after
                _ = file:del_dir_r(Tmp)
            end
    end.

form_tag(none) -> "any";
form_tag(with_bit) -> "with-extension-bit";
form_tag(without_bit) -> "without-extension-bit".

rules_tag(Rules) -> lists:join("+", [atom_to_list(R) || R <- Rules]).

is_complete(Dir, Key) ->
    file:read_file(filename:join(Dir, "stamp")) =:= {ok, Key}.

%%---------------------------------------------------------------------------
%% Where the modules come from.
%% Returns {[{SetName, [{FileName, Text}]}], ReplacedFileNames}: set "v1"/"v2" holds
%% the modules of the version; for a 4.x CDD a second set named after the edition's
%% directory (e.g. "cdd-v2.4.1") holds the CDD, and the CDD file of the v2 set is
%% dropped (its name is returned in ReplacedFileNames, so that patch sections for
%% it are skipped instead of failing).

sources(AsnDir, v1, _, _) ->
    Dir = version_dir(AsnDir, v1),
    {[{"v1", read_dir(Dir)}], []};
sources(AsnDir, v2, Cdd, CddDir0) ->
    Dir = version_dir(AsnDir, v2),
    Cpm = read_dir(Dir),
    {ok, {_, {Major, Minor}, Sub}} = edition(Cdd),
    Own = [F || {F, T} <- Cpm, defines(T, F, "ETSI-ITS-CDD")],
    CddDir = case CddDir0 of
                 undefined when Cdd =:= "2.1.1" -> Dir;
                 undefined -> find_cdd_dir(AsnDir, Dir, Sub, Cdd);
                 D -> D
             end,
    CddFiles = [{F, T} || {F, T} <- read_dir(CddDir), defines(T, F, "ETSI-ITS-CDD")],
    CddFile = case CddFiles of
                  [One] -> One;
                  [] -> throw({fatal, "no .asn file in ~ts defines module ETSI-ITS-CDD", [CddDir]});
                  _ -> throw({fatal, "more than one .asn file in ~ts defines ETSI-ITS-CDD", [CddDir]})
              end,
    check_oid(CddFile, CddDir, Cdd, Major, Minor),
    case Cdd of
        "2.1.1" ->
            %% CDD 3.1 stays in the v2 set (erlang-modules.patch patches it there).
            Rest = [S || S = {N, _} <- Cpm, not lists:member(N, Own)],
            {[{"v2", lists:keysort(1, [CddFile | Rest])}], []};
        _ ->
            Rest = [S || S = {N, _} <- Cpm, not lists:member(N, Own)],
            {[{"v2", Rest}, {Sub, [CddFile]}], Own}
    end.

find_cdd_dir(AsnDir, VersionDir, Sub, Cdd) ->
    Cands = lists:usort([filename:join(AsnDir, Sub),
                         filename:join(filename:dirname(filename:absname(VersionDir)), Sub)]),
    case [C || C <- Cands, filelib:wildcard(filename:join(C, "*.asn")) =/= []] of
        [C | _] -> C;
        [] -> throw({fatal, "no CDD V~ts modules: none of ~ts has .asn files; give --cdd-dir DIR "
                            "(e.g. the etsi-asn1 folder's ~ts)", [Cdd, lists:join(", ", Cands), Sub]})
    end.

%% The module OID of the CDD must name the edition asked for.
check_oid({F, T}, Dir, Cdd, Major, Minor) ->
    RE = "ETSI-ITS-CDD\\s*\\{[^}]*major-version-(\\d+)\\s*\\(\\d+\\)\\s*minor-version-(\\d+)\\s*\\(\\d+\\)",
    case re:run(skip_comments(T), RE, [{capture, all_but_first, list}]) of
        {match, [Ma, Mi]} ->
            case {list_to_integer(Ma), list_to_integer(Mi)} of
                {Major, Minor} -> ok;
                {A, B} ->
                    throw({fatal, "~ts/~ts is CDD ~b.~b, but --cdd ~ts is CDD ~b.~b",
                           [Dir, F, A, B, Cdd, Major, Minor]})
            end;
        nomatch -> throw({fatal, "cannot read the module OID of ~ts/~ts", [Dir, F]})
    end.

defines(Text, File, Module) ->
    case catch module_name(Text, File) of
        Module -> true;
        _ -> false
    end.

read_dir(Dir) ->
    Files = lists:sort(filelib:wildcard(filename:join(Dir, "*.asn"))),
    [throw({fatal, "no .asn modules in ~ts", [Dir]}) || Files =:= []],
    %% CRLF -> LF: the CDD V2.4.1 file has CRLF line ends; patches are written
    %% against LF text. Comments stay byte for byte (asn1ct reads Latin-1 comments).
    [{filename:basename(F), binary:replace(read(F), <<"\r\n">>, <<"\n">>, [global])} || F <- Files].

version_dir(Dir, V) ->
    Sub = filename:join(Dir, atom_to_list(V)),
    case filelib:wildcard(filename:join(Sub, "*.asn")) of
        [] -> Dir;
        _ -> Sub
    end.

read(F) ->
    case file:read_file(F) of
        {ok, B} -> B;
        {error, R} -> throw({fatal, "cannot read ~ts: ~ts", [F, file:format_error(R)]})
    end.

%%---------------------------------------------------------------------------
%% Building

build(Dir, V, Cdd, Sets0, Replaced, Patch, CddPatch, Form, Rules, Verbose) ->
    Sets1 = [{S, apply_patch(Patch, S, Srcs, Replaced)} || {S, Srcs} <- Sets0],
    Sets2 = case Cdd of
                C when C =:= none; C =:= "2.1.1" -> Sets1;
                _ ->
                    {ok, {_, {Ma, Mi}, Sub}} = edition(Cdd),
                    [case S of
                         Sub -> {S, apply_patch(CddPatch, S, Srcs, [])};
                         "v2" -> {S, import_oid(Srcs, Ma, Mi)};
                         _ -> {S, Srcs}
                     end || {S, Srcs} <- Sets1]
            end,
    Sources = set_form(Form, lists:append([Srcs || {_, Srcs} <- Sets2])),
    _ = V,
    Mods = [{module_name(Text, File), File, Text} || {File, Text} <- Sources],
    Names = [M || {M, _, _} <- Mods],
    [throw({fatal, "two files define module ~ts", [M]}) || M <- lists:usort(Names),
                                                           length([x || N <- Names, N =:= M]) > 1],
    [ok = file:write_file(filename:join(Dir, M ++ ".asn"), T) || {M, _, T} <- Mods],
    Deps = [{M, [D || D <- imports(T), lists:member(D, Names), D =/= M]} || {M, _, T} <- Mods],
    Order = topo_sort(Deps, []),
    lists:foreach(
      fun(M) ->
              Src = filename:join(Dir, M ++ ".asn"),
              {Res, Out} = capture(fun() -> catch asn1ct:compile(Src, Rules ++ [{outdir, Dir}, {i, Dir}]) end),
              [io:format(standard_error, "~ts", [Out]) || Verbose],
              case Res of
                  ok -> ok;
                  _ -> throw({fatal, "asn1ct:compile of module ~ts failed: ~tp~n~ts", [M, Res, Out]})
              end
      end, Order).

%% 4.x: the CPM modules import `ETSI-ITS-CDD {... major-version-3 (3)
%% minor-version-1 (1)}`; deployed stacks rewrite that OID to the 4.x CDD's. Erlang
%% resolves IMPORTS by module name only (measured: a bogus OID compiles the same),
%% so this edit has no effect on the generated code; it keeps the compiled copies
%% equal to what the deployed stacks compile.
import_oid(Srcs, Ma, Mi) ->
    RE = "(FROM\\s+ETSI-ITS-CDD\\s*\\{[^}]*?)major-version-3\\s*\\(3\\)\\s*minor-version-1\\s*\\(1\\)",
    New = iolist_to_binary(io_lib:format("\\1major-version-~b (~b) minor-version-~b (~b)", [Ma, Ma, Mi, Mi])),
    [{F, re:replace(T, RE, New, [global, {return, binary}])} || {F, T} <- Srcs].

%% The ASN.1 module name: the first identifier after leading comments.
module_name(Text, File) ->
    case re:run(skip_comments(Text), "^([A-Za-z][A-Za-z0-9-]*)", [{capture, all_but_first, list}]) of
        {match, [M]} -> M;
        nomatch -> throw({fatal, "cannot find the module name in ~ts", [File]})
    end.

skip_comments(T) ->
    case string:trim(T, leading) of
        <<"--", R/binary>> ->
            case binary:split(R, <<"\n">>) of
                [_, Rest] -> skip_comments(Rest);
                [_] -> <<>>
            end;
        <<"/*", R/binary>> ->
            case binary:split(R, <<"*/">>) of
                [_, Rest] -> skip_comments(Rest);
                [_] -> <<>>
            end;
        Rest -> Rest
    end.

%% Module names after FROM (comments removed; only used to order compilation).
imports(Text) ->
    NoBlock = re:replace(Text, "/\\*.*?\\*/", " ", [global, dotall, {return, binary}]),
    NoLine = re:replace(NoBlock, "--[^\\n]*", " ", [global, {return, binary}]),
    case re:run(NoLine, "\\bFROM\\s+([A-Z][A-Za-z0-9-]*)", [global, {capture, all_but_first, list}]) of
        {match, Ms} -> lists:usort([M || [M] <- Ms]);
        nomatch -> []
    end.

topo_sort([], Acc) -> lists:reverse(Acc);
topo_sort(Deps, Acc) ->
    case [M || {M, Ds} <- Deps, Ds -- Acc =:= []] of
        [] -> throw({fatal, "circular IMPORTS among ~p", [[M || {M, _} <- Deps]]});
        Ready ->
            topo_sort([D || D = {M, _} <- Deps, not lists:member(M, Ready)], lists:reverse(Ready, Acc))
    end.

%% v2, without-extension-bit: WrappedCpmContainers SIZE(1..8,...) -> SIZE(1..8).
set_form(without_bit, Sources) ->
    RE = "(WrappedCpmContainers\\s*::=\\s*SEQUENCE\\s*\\(?\\s*SIZE\\s*\\(\\s*1\\s*\\.\\.\\s*8)\\s*,\\s*\\.\\.\\.\\s*\\)",
    Hits = [F || {F, T} <- Sources, re:run(T, RE) =/= nomatch],
    case Hits of
        [_] -> ok;
        _ -> throw({fatal, "expected exactly one extensible WrappedCpmContainers definition, found it in ~p",
                    [Hits]})
    end,
    [{F, re:replace(T, RE, "\\1)", [{return, binary}])} || {F, T} <- Sources];
set_form(_, Sources) -> Sources.

%%---------------------------------------------------------------------------
%% Records of the generated .hrl files: #{RecordName => [{Field, required|optional}]}

records(Dir) ->
    lists:foldl(
      fun(Hrl, Acc) ->
              {ok, Text0} = file:read_file(Hrl),
              Text = re:replace(Text0, "%[^\\n]*", "", [global, {return, binary}]),
              {match, Rs} = re:run(Text, "-record\\('?([^',]+)'?,\\s*\\{(.*?)\\}\\)\\.",
                                   [global, dotall, {capture, all_but_first, binary}]),
              lists:foldl(
                fun([Name, Body], A) ->
                        Fields = [case string:split(string:trim(F), "=") of
                                      [N] -> {binary_to_atom(string:trim(N)), required};
                                      [N, _] -> {binary_to_atom(string:trim(N)), optional}
                                  end || F <- string:lexemes(Body, ","), string:trim(F) =/= <<>>],
                        A#{binary_to_atom(Name) => Fields}
                end, Acc, Rs)
      end, #{}, filelib:wildcard(filename:join(Dir, "*.hrl"))).

%%---------------------------------------------------------------------------
%% Runs Fun with its output (and that of processes it spawns) captured.
capture(Fun) ->
    Old = group_leader(),
    GL = spawn(fun() -> gl_loop([]) end),
    group_leader(GL, self()),
    Res = try Fun() after group_leader(Old, self()) end,
    GL ! {get, self()},
    receive {captured, Out} -> {Res, Out} after 5000 -> {Res, <<>>} end.

gl_loop(Acc) ->
    receive
        {io_request, From, Ref, Req} ->
            {Reply, Acc1} = gl_request(Req, Acc),
            From ! {io_reply, Ref, Reply},
            gl_loop(Acc1);
        {get, Pid} ->
            Pid ! {captured, unicode:characters_to_binary(lists:reverse(Acc))}
    end.

gl_request({put_chars, _Enc, Chars}, Acc) -> {ok, [chars(Chars) | Acc]};
gl_request({put_chars, Chars}, Acc) -> {ok, [chars(Chars) | Acc]};
gl_request({put_chars, _Enc, M, F, A}, Acc) -> {ok, [chars(catch apply(M, F, A)) | Acc]};
gl_request({put_chars, M, F, A}, Acc) -> {ok, [chars(catch apply(M, F, A)) | Acc]};
gl_request({requests, Rs}, Acc) ->
    lists:foldl(fun(R, {_, A}) -> gl_request(R, A) end, {ok, Acc}, Rs);
gl_request({get_geometry, _}, Acc) -> {{error, enotsup}, Acc};
gl_request({setopts, _}, Acc) -> {ok, Acc};
gl_request(getopts, Acc) -> {[{binary, false}, {encoding, unicode}], Acc};
gl_request(_, Acc) -> {{error, enotsup}, Acc}.

chars(C) ->
    case catch unicode:characters_to_binary(C) of
        B when is_binary(B) -> B;
        _ -> iolist_to_binary(io_lib:format("~tp", [C]))
    end.

hex(Bin) -> [io_lib:format("~2.16.0b", [B]) || <<B>> <= Bin].

%%---------------------------------------------------------------------------
%% A strict unified-diff applier: only the sections for files of set S (paths
%% "<S>/<file>.asn" after the a/ b/ prefix, e.g. v2/ETSI-ITS-CDD.asn or
%% cdd-v2.4.1/ETSI-ITS-CDD.asn). Every hunk must match exactly (it may only move
%% by whole lines); otherwise the build stops, because the patch is meant for these
%% exact modules. Sections for files in Skip (replaced by another edition) are ignored.

apply_patch(<<>>, _S, Sources, _Skip) -> Sources;
apply_patch(Patch, S, Sources, Skip) ->
    Lines = binary:split(Patch, <<"\n">>, [global]),
    Sections = sections(Lines, []),
    Mine = [{F, Hs} || {Path, Hs} <- Sections,
                       {Dir, F} <- [split_path(Path)], Dir =:= S, not lists:member(F, Skip)],
    lists:foldl(
      fun({F, Hunks}, Srcs) ->
              case lists:keyfind(F, 1, Srcs) of
                  false -> throw({fatal, "the patch changes ~ts/~ts, which is not among the modules", [S, F]});
                  {F, Text} ->
                      TL = binary:split(Text, <<"\n">>, [global]),
                      New = apply_hunks(Hunks, TL, 0, F),
                      lists:keyreplace(F, 1, Srcs, {F, iolist_to_binary(lists:join(<<"\n">>, New))})
              end
      end, Sources, Mine).

split_path(Path) ->
    P = case Path of
            <<"b/", R/binary>> -> R;
            _ -> Path
        end,
    case filename:split(binary_to_list(P)) of
        [D, F] -> {D, F};
        _ -> {none, binary_to_list(P)}
    end.

%% [{Path, [{OldStart, OldLines, NewLines}]}]
sections([<<"--- ", _/binary>>, <<"+++ ", New/binary>> | T], Acc) ->
    [Path | _] = binary:split(New, <<"\t">>),
    {Hunks, Rest} = hunks(T, []),
    sections(Rest, [{string:trim(Path), Hunks} | Acc]);
sections([_ | T], Acc) -> sections(T, Acc);
sections([], Acc) -> lists:reverse(Acc).

hunks([<<"@@ ", H/binary>> | T], Acc) ->
    {match, [OS, OC, NC]} =
        re:run(H, "^-(\\d+)(?:,(\\d+))? \\+\\d+(?:,(\\d+))? @@", [{capture, all_but_first, list}]),
    OldCount = count(OC),
    NewCount = count(NC),
    {Old, New, Rest} = hunk_body(T, OldCount, NewCount, [], []),
    hunks(Rest, [{list_to_integer(OS), Old, New} | Acc]);
hunks(T, Acc) -> {lists:reverse(Acc), T}.

count("") -> 1;
count(S) -> list_to_integer(S).

hunk_body([<<"\\", _/binary>> | T], O, N, OA, NA) -> hunk_body(T, O, N, OA, NA);
hunk_body(T, 0, 0, OA, NA) -> {lists:reverse(OA), lists:reverse(NA), T};
hunk_body([<<" ", L/binary>> | T], O, N, OA, NA) -> hunk_body(T, O - 1, N - 1, [L | OA], [L | NA]);
hunk_body([<<>> | T], O, N, OA, NA) when O > 0, N > 0 -> hunk_body(T, O - 1, N - 1, [<<>> | OA], [<<>> | NA]);
hunk_body([<<"-", L/binary>> | T], O, N, OA, NA) when O > 0 -> hunk_body(T, O - 1, N, [L | OA], NA);
hunk_body([<<"+", L/binary>> | T], O, N, OA, NA) when N > 0 -> hunk_body(T, O, N - 1, OA, [L | NA]);
hunk_body(_, _, _, _, _) -> throw({fatal, "malformed hunk in the patch", []}).

%% Offset: lines added so far by earlier hunks of the same file.
apply_hunks([], Lines, _, _) -> Lines;
apply_hunks([{Start, Old, New} | T], Lines, Offset, F) ->
    Want = max(Start - 1 + Offset, 0),
    Pos = find_block(Old, Lines, Want, F),
    {Before, AtAndAfter} = lists:split(Pos, Lines),
    After = lists:nthtail(length(Old), AtAndAfter),
    apply_hunks(T, Before ++ New ++ After, Offset + length(New) - length(Old), F).

find_block(Old, Lines, Want, F) ->
    case lists:sublist(Lines, Want + 1, length(Old)) =:= Old of
        true -> Want;
        false -> search_block(Old, Lines, Want, F)
    end.

search_block(Old, Lines, Want, F) ->
    N = length(Lines),
    Cands = lists:sort([{abs(P - Want), P} || P <- lists:seq(0, max(N - length(Old), 0)),
                                               lists:sublist(Lines, P + 1, length(Old)) =:= Old]),
    case Cands of
        [{_, P} | _] -> P;
        [] -> throw({fatal, "a patch hunk for ~ts (near line ~b) does not match the module", [F, Want + 1]})
    end.
