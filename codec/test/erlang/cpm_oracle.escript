#!/usr/bin/env escript
%% -*- erlang -*-
%%! -noshell
%%
%% cpm_oracle.escript - independent UPER cross-check of CPM messages with
%% Erlang/OTP's asn1 application (the ASN.1 compiler behind `erlc -buper`).
%%
%% Usage:
%%   cpm_oracle.escript --asn-dir DIR --version v1|v2 [--work-dir DIR]
%%                      [--cpm-containers-length with-extension-bit|without-extension-bit]
%%                      [--object-age check|skip] [--patch FILE|none] [--verbose]
%%                      FILE...
%%
%% For every FILE (one bare UPER PDU of the given version: root PDU `CPM` of
%% CPM-PDU-Descriptions for v1, `CollectivePerceptionMessage` for v2) the
%% oracle decodes the bytes with Erlang's decoder, re-encodes the decoded value
%% with Erlang's encoder and compares the result with the input, bit for bit.
%% Output (stdout), one line per file:
%%   ok FILE
%%   mismatch FILE: <details, with the first differing byte offset>
%%   decode-error FILE: <reason>
%%   skipped FILE: <reason>                 (only with --object-age skip)
%% then, if files were skipped, a line "K skipped", and as the final line
%%   N passed, M failed
%% Exit status: 0 when M == 0 and N > 0; 1 otherwise; 2 for usage errors;
%% 3 when the modules cannot be prepared or compiled.
%%
%% --asn-dir DIR: either the directory holding the .asn modules of the version,
%%   or a directory with v1/ and v2/ subdirectories (e.g. the etsi-asn1 root).
%%   The modules are read-only inputs: they are copied into the work dir, the
%%   patch (default: erlang-modules.patch next to this script) is applied to the
%%   copies, each copy is saved under its ASN.1 module name (Erlang resolves
%%   IMPORTS ... FROM <Module> through <Module>.asn / <Module>.asn1db) and
%%   compiled with asn1ct (uper) in dependency order.
%% --work-dir DIR: where compiled modules are cached (default: the user cache
%%   directory, ~/.cache/cpm-erlang-oracle). One subdirectory per version, form
%%   and content hash of (modules, patch, options, OTP and asn1 versions); a
%%   cache entry is built in a private temporary directory and renamed into
%%   place, so parallel runs do not see half-built entries.
%% --cpm-containers-length (v2 only; ignored for v1): the form of the
%%   `cpmContainers` length (WrappedCpmContainers ::= SEQUENCE SIZE(1..8,...)).
%%   with-extension-bit (default) compiles the list as written, which Erlang
%%   encodes with the extension bit (X.691 as written). without-extension-bit
%%   compiles the Erlang copy with SIZE(1..8) (no extension marker), which is
%%   the 3-bit count the deployed asn1c-based stacks and Wireshark use; this
%%   edit is made here (not in the patch) because it deliberately changes the
%%   wire format of that one length.
%% --object-age (v2 only): Erlang/OTP 25 encodes PerceivedObject.objectAge,
%%   declared `DeltaTimeMilliSecondSigned (0..2047)`, with the parent type's
%%   range -2048..2047 (12 bits) instead of the effective constraint 0..2047
%%   (11 bits, X.680 serial application of constraints / X.691 effective
%%   constraint). The patch rewrites the field as `INTEGER (0..2047)` (same
%%   value set, same X.691 encoding), so by default (check) the field is
%%   cross-checked like any other. `skip` reports every file whose decoded
%%   value really contains an objectAge as skipped instead of comparing it
%%   (counted separately, neither passed nor failed). v1's ObjectAge is
%%   `INTEGER (0..1500)`, a direct constraint that Erlang encodes correctly
%%   (11 bits), so v1 needs no handling.
%%
%% Note: a decode/re-encode round trip only detects disagreements that change
%% the bits or break decoding. If Erlang and the encoder of FILE read a field
%% with the same wrong width, the round trip still succeeds.
-mode(compile).

-define(ORACLE_VSN, 1).

main(Args) ->
    try
        Opts = parse_args(Args, defaults()),
        halt(run(Opts))
    catch
        throw:{usage, Fmt, As} ->
            io:format(standard_error, "cpm_oracle: " ++ Fmt ++ "~n~ts", As ++ [usage()]),
            halt(2);
        throw:{fatal, Fmt, As} ->
            io:format(standard_error, "cpm_oracle: " ++ Fmt ++ "~n", As),
            halt(3)
    end.

usage() ->
    "usage: cpm_oracle.escript --asn-dir DIR --version v1|v2 [--work-dir DIR]\n"
    "         [--cpm-containers-length with-extension-bit|without-extension-bit]\n"
    "         [--object-age check|skip] [--patch FILE|none] [--verbose] FILE...\n".

%%---------------------------------------------------------------------------
%% Arguments

defaults() ->
    #{asn_dir => undefined, version => undefined,
      work_dir => filename:basedir(user_cache, "cpm-erlang-oracle"),
      form => with_bit, object_age => check,
      patch => filename:join(script_dir(), "erlang-modules.patch"),
      verbose => false, files => []}.

script_dir() ->
    filename:dirname(filename:absname(escript:script_name())).

parse_args([], O = #{files := Fs}) ->
    [throw({usage, "--asn-dir is required", []}) || maps:get(asn_dir, O) =:= undefined],
    [throw({usage, "--version is required", []}) || maps:get(version, O) =:= undefined],
    [throw({usage, "no input files", []}) || Fs =:= []],
    O#{files := lists:reverse(Fs)};
parse_args(["--asn-dir", D | T], O) -> parse_args(T, O#{asn_dir := D});
parse_args(["--version", V | T], O) ->
    case V of
        "v1" -> parse_args(T, O#{version := v1});
        "v2" -> parse_args(T, O#{version := v2});
        "1" -> parse_args(T, O#{version := v1});
        "2" -> parse_args(T, O#{version := v2});
        _ -> throw({usage, "bad --version ~ts (v1 or v2)", [V]})
    end;
parse_args(["--work-dir", D | T], O) -> parse_args(T, O#{work_dir := D});
parse_args(["--cpm-containers-length", F | T], O) ->
    case F of
        "with-extension-bit" -> parse_args(T, O#{form := with_bit});
        "without-extension-bit" -> parse_args(T, O#{form := without_bit});
        _ -> throw({usage, "bad --cpm-containers-length ~ts", [F]})
    end;
parse_args(["--object-age", M | T], O) ->
    case M of
        "check" -> parse_args(T, O#{object_age := check});
        "skip" -> parse_args(T, O#{object_age := skip});
        _ -> throw({usage, "bad --object-age ~ts (check or skip)", [M]})
    end;
parse_args(["--patch", "none" | T], O) -> parse_args(T, O#{patch := none});
parse_args(["--patch", P | T], O) -> parse_args(T, O#{patch := P});
parse_args(["--verbose" | T], O) -> parse_args(T, O#{verbose := true});
parse_args(["--" | T], O = #{files := Fs}) ->
    parse_args([], O#{files := lists:reverse(T, Fs)});
parse_args(["--" ++ _ = Opt | _], _) -> throw({usage, "unknown or incomplete option ~ts", [Opt]});
parse_args([F | T], O = #{files := Fs}) -> parse_args(T, O#{files := [F | Fs]}).

%%---------------------------------------------------------------------------
%% Main

root(v1) -> {'CPM-PDU-Descriptions', 'CPM'};
root(v2) -> {'CPM-PDU-Descriptions', 'CollectivePerceptionMessage'}.

run(O = #{version := V, files := Files}) ->
    Dir = prepare(O),
    true = code:add_patha(Dir),
    {Mod, Type} = root(V),
    case code:ensure_loaded(Mod) of
        {module, Mod} -> ok;
        E -> throw({fatal, "cannot load ~p from ~ts: ~p", [Mod, Dir, E]})
    end,
    AgeIdx = case {V, maps:get(object_age, O)} of
                 {v2, skip} -> object_age_index(Dir);
                 _ -> none
             end,
    io:format(standard_error, "cpm_oracle: ~p, cpmContainers ~ts, objectAge ~p, modules in ~ts~n",
              [V, form_name(V, maps:get(form, O)), maps:get(object_age, O), Dir]),
    Results = [check_file(F, Mod, Type, AgeIdx, O) || F <- Files],
    Count = fun(K) -> length([x || R <- Results, R =:= K]) end,
    {P, S, M} = {Count(pass), Count(skip), Count(fail)},
    [io:format("~b skipped~n", [S]) || S > 0],
    io:format("~b passed, ~b failed~n", [P, M]),
    case M =:= 0 andalso P > 0 of
        true -> 0;
        false -> 1
    end.

form_name(v1, _) -> "n/a (v1)";
form_name(v2, with_bit) -> "with-extension-bit";
form_name(v2, without_bit) -> "without-extension-bit".

check_file(F, Mod, Type, AgeIdx, O) ->
    case file:read_file(F) of
        {error, R} ->
            out("decode-error ~ts: cannot read file: ~ts", [F, file:format_error(R)]),
            fail;
        {ok, Bin} ->
            case catch Mod:decode(Type, Bin) of
                {ok, Val} ->
                    [io:format(standard_error, "~ts:~n~p~n", [F, Val]) || maps:get(verbose, O)],
                    case AgeIdx =/= none andalso count_object_age(Val, AgeIdx) of
                        N when is_integer(N), N > 0 ->
                            out("skipped ~ts: ~b PerceivedObject(s) with objectAge, which "
                                "Erlang/OTP encodes with 12 bits instead of 11", [F, N]),
                            skip;
                        _ ->
                            compare(F, Bin, catch Mod:encode(Type, Val))
                    end;
                Err ->
                    out("decode-error ~ts: ~ts", [F, reason(Err)]),
                    fail
            end
    end.

compare(F, Bin, {ok, Bin}) ->
    out("ok ~ts", [F]),
    pass;
compare(F, Bin, {ok, Enc}) when is_binary(Enc) ->
    {Off, Bit} = first_difference(Bin, Enc, 0),
    Detail = case {Off < byte_size(Bin), Off < byte_size(Enc)} of
                 {true, true} ->
                     io_lib:format("input 0x~2.16.0b, re-encoding 0x~2.16.0b (first differing bit ~b)",
                                   [binary:at(Bin, Off), binary:at(Enc, Off), Bit]);
                 {false, true} -> "the input ends there";
                 {true, false} -> "the re-encoding ends there"
             end,
    out("mismatch ~ts: first differing byte offset ~b: ~ts; input ~b bytes, re-encoding ~b bytes; "
        "input ~ts; re-encoding ~ts", [F, Off, Detail, byte_size(Bin), byte_size(Enc), hex(Bin), hex(Enc)]),
    fail;
compare(F, Bin, Other) ->
    out("mismatch ~ts: first differing byte offset 0: the decoded value could not be re-encoded "
        "(~ts); input ~b bytes ~ts", [F, reason(Other), byte_size(Bin), hex(Bin)]),
    fail.

first_difference(<<A, RA/binary>>, <<A, RB/binary>>, N) -> first_difference(RA, RB, N + 1);
first_difference(<<A, _/binary>>, <<B, _/binary>>, N) -> {N, N * 8 + leading_zeros(A bxor B, 7)};
first_difference(_, _, N) -> {N, N * 8}.

leading_zeros(X, I) when I >= 0, (X bsr I) band 1 =:= 1 -> 7 - I;
leading_zeros(X, I) when I > 0 -> leading_zeros(X, I - 1);
leading_zeros(_, _) -> 8.

hex(Bin) -> [io_lib:format("~2.16.0b", [B]) || <<B>> <= Bin].

reason({error, {asn1, {Reason, [{M, F, A, Info} | _]}}}) ->
    Arity = if is_list(A) -> length(A); true -> A end,
    one_line(io_lib:format("~tP in ~tp:~tp/~b line ~p",
                           [Reason, 8, M, F, Arity, proplists:get_value(line, Info, unknown)]));
reason({error, {asn1, Reason}}) -> one_line(io_lib:format("~tP", [Reason, 10]));
reason({'EXIT', Reason}) -> one_line(io_lib:format("crash: ~tP", [Reason, 10]));
reason(Other) -> one_line(io_lib:format("~tP", [Other, 10])).

one_line(Chars) ->
    re:replace(Chars, "\\s*\\n\\s*", " ", [global, unicode, {return, list}]).

out(Fmt, As) -> io:format(Fmt ++ "~n", As).

%% Number of 'PerceivedObject' records (v2) in a decoded value whose objectAge
%% (record element Idx) is present.
count_object_age(T, Idx) when is_tuple(T) ->
    Own = case tuple_size(T) > Idx andalso element(1, T) =:= 'PerceivedObject'
              andalso element(Idx, T) =/= asn1_NOVALUE of
              true -> 1;
              false -> 0
          end,
    Own + lists:sum([count_object_age(E, Idx) || E <- tl(tuple_to_list(T))]);
count_object_age(L, Idx) when is_list(L) ->
    lists:sum([count_object_age(E, Idx) || E <- L]);
count_object_age(_, _) -> 0.

%% Element index of objectAge in the generated 'PerceivedObject' record.
object_age_index(Dir) ->
    Hrl = filename:join(Dir, "ETSI-ITS-CDD.hrl"),
    {ok, Text} = file:read_file(Hrl),
    case re:run(Text, "-record\\('PerceivedObject',\\s*\\{(.*?)\\}\\)\\.",
                [dotall, {capture, all_but_first, binary}]) of
        {match, [Body]} ->
            Fields = [hd(string:lexemes(string:trim(F), " =")) ||
                         F <- string:lexemes(binary_to_list(Body), ","), string:trim(F) =/= ""],
            case string:str(Fields, ["objectAge"]) of
                0 -> throw({fatal, "no objectAge field in PerceivedObject (~ts)", [Hrl]});
                I -> I + 1
            end;
        _ -> throw({fatal, "no PerceivedObject record in ~ts", [Hrl]})
    end.

%%---------------------------------------------------------------------------
%% Preparing and compiling the modules (cached)

prepare(O = #{asn_dir := AsnDir0, version := V, form := Form, patch := PatchFile, work_dir := Work}) ->
    AsnDir = version_dir(AsnDir0, V),
    Files = lists:sort(filelib:wildcard(filename:join(AsnDir, "*.asn"))),
    [throw({fatal, "no .asn modules in ~ts", [AsnDir]}) || Files =:= []],
    Sources = [{filename:basename(F), read(F)} || F <- Files],
    Patch = case PatchFile of
                none -> <<>>;
                _ -> read(PatchFile)
            end,
    EffForm = case V of v1 -> none; v2 -> Form end,
    _ = application:load(asn1),
    {ok, Asn1Vsn} = application:get_key(asn1, vsn),
    Key = erlang:md5(term_to_binary({?ORACLE_VSN, V, EffForm, Sources, Patch,
                                     erlang:system_info(otp_release), Asn1Vsn})),
    Name = lists:flatten(io_lib:format("~p-~ts-~ts", [V, form_tag(EffForm), hex(binary:part(Key, 0, 6))])),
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
                build(Tmp, V, Sources, Patch, EffForm, maps:get(verbose, O)),
                ok = file:write_file(filename:join(Tmp, "stamp"), Key),
                _ = file:del_dir_r(Final) =:= ok orelse is_complete(Final, Key),
                case file:rename(Tmp, Final) of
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

is_complete(Dir, Key) ->
    file:read_file(filename:join(Dir, "stamp")) =:= {ok, Key}.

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

build(Dir, V, Sources0, Patch, Form, Verbose) ->
    Sources1 = apply_patch(Patch, atom_to_list(V), Sources0),
    Sources = set_form(Form, Sources1),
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
              {Res, Out} = capture(fun() -> catch asn1ct:compile(Src, [uper, {outdir, Dir}, {i, Dir}]) end),
              [io:format(standard_error, "~ts", [Out]) || Verbose],
              case Res of
                  ok -> ok;
                  _ -> throw({fatal, "asn1ct:compile of module ~ts failed: ~tp~n~ts", [M, Res, Out]})
              end
      end, Order).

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

%%---------------------------------------------------------------------------
%% A strict unified-diff applier (only the sections for files of this version,
%% i.e. paths "<version>/<file>.asn" after the a/ b/ prefix). Every hunk must
%% match exactly (it may only move by whole lines); otherwise the build stops,
%% because the patch is meant for these exact modules.

apply_patch(<<>>, _V, Sources) -> Sources;
apply_patch(Patch, V, Sources) ->
    Lines = binary:split(Patch, <<"\n">>, [global]),
    Sections = sections(Lines, []),
    Mine = [{F, Hs} || {Path, Hs} <- Sections,
                       {Dir, F} <- [split_path(Path)], Dir =:= V],
    lists:foldl(
      fun({F, Hunks}, Srcs) ->
              case lists:keyfind(F, 1, Srcs) of
                  false -> throw({fatal, "the patch changes ~ts/~ts, which is not among the modules", [V, F]});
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
