#!/usr/bin/env escript
%% -*- erlang -*-
%%! -noshell
%%
%% cpm_oracle.escript - independent UPER cross-check of CPM messages with
%% Erlang/OTP's asn1 application (the ASN.1 compiler behind `erlc -buper`).
%%
%% Usage:
%%   cpm_oracle.escript --asn-dir DIR --version v1|v2 [--work-dir DIR]
%%                      [--cdd 2.1.1|2.2.1|2.4.1] [--cdd-dir DIR] [--cdd-patch FILE|none]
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
%% --cdd EDITION (v2 only; ignored for v1): the edition of the Common Data
%%   Dictionary (ETSI TS 102 894-2) the v2 CPM modules are compiled against.
%%   2.1.1 (default) is CDD 3.1, the one TS 103 324 V2.1.1 imports: the CDD in the
%%   v2 directory, as before this option existed. 2.2.1 (CDD 4.1) and 2.4.1 (CDD 4.3)
%%   are the 4.x dialect of deployed stacks (vanetza, Artery, Wireshark 4.4+); five
%%   CPM types then encode differently (CDD-EDITIONS.md). Their CDD is taken from
%%   cdd-v2.2.1/ or cdd-v2.4.1/ in --asn-dir (or beside the v2 directory), or from
%%   --cdd-dir. The CDD's module OID must name the edition (else exit 3). The CPM
%%   modules' imports of CDD 3.1 are rewritten to the 4.x OID, as deployed stacks do
%%   (Erlang itself resolves IMPORTS by module name only).
%% --cdd-dir DIR: take the CDD (the .asn file in DIR that defines ETSI-ITS-CDD)
%%   from DIR, e.g. when --asn-dir is a build tree's copy without cdd-v2.x folders.
%% --cdd-patch FILE|none: the patch applied to a 4.x CDD (default:
%%   erlang-cdd-v2.2.1.patch / erlang-cdd-v2.4.1.patch next to this script; the
%%   same wire-format-preserving fixes as erlang-modules.patch makes to CDD 3.1).
%%   --patch none disables it too. Unused for 2.1.1, which erlang-modules.patch covers.
%% --work-dir DIR: where compiled modules are cached (default: the user cache
%%   directory, ~/.cache/cpm-erlang-oracle). One subdirectory per version, CDD
%%   edition, form and content hash of (modules, patches, options, OTP and asn1
%%   versions); a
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
    "         [--cdd 2.1.1|2.2.1|2.4.1] [--cdd-dir DIR] [--cdd-patch FILE|none]\n"
    "         [--cpm-containers-length with-extension-bit|without-extension-bit]\n"
    "         [--object-age check|skip] [--patch FILE|none] [--verbose] FILE...\n".

%%---------------------------------------------------------------------------
%% Arguments

defaults() ->
    #{asn_dir => undefined, version => undefined,
      work_dir => filename:basedir(user_cache, "cpm-erlang-oracle"),
      form => with_bit, object_age => check, cdd => "2.1.1", cdd_dir => undefined,
      cdd_patch => default,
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
parse_args(["--cdd", E | T], O) ->
    case lists:keymember(E, 1, [{"2.1.1"}, {"2.2.1"}, {"2.4.1"}]) of
        true -> parse_args(T, O#{cdd := E});
        false -> throw({usage, "bad --cdd ~ts (2.1.1, 2.2.1 or 2.4.1)", [E]})
    end;
parse_args(["--cdd-dir", D | T], O) -> parse_args(T, O#{cdd_dir := D});
parse_args(["--cdd-patch", "none" | T], O) -> parse_args(T, O#{cdd_patch := none});
parse_args(["--cdd-patch", P | T], O) -> parse_args(T, O#{cdd_patch := P});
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
    io:format(standard_error, "cpm_oracle: ~p~ts, cpmContainers ~ts, objectAge ~p, modules in ~ts~n",
              [V, cdd_name(V, maps:get(cdd, O)), form_name(V, maps:get(form, O)),
               maps:get(object_age, O), Dir]),
    Results = [check_file(F, Mod, Type, AgeIdx, O) || F <- Files],
    Count = fun(K) -> length([x || R <- Results, R =:= K]) end,
    {P, S, M} = {Count(pass), Count(skip), Count(fail)},
    [io:format("~b skipped~n", [S]) || S > 0],
    io:format("~b passed, ~b failed~n", [P, M]),
    case M =:= 0 andalso P > 0 of
        true -> 0;
        false -> 1
    end.

cdd_name(v1, _) -> "";
cdd_name(v2, "2.1.1") -> " (CDD 3.1 = V2.1.1)";
cdd_name(v2, "2.2.1") -> " (CDD 4.1 = V2.2.1)";
cdd_name(v2, "2.4.1") -> " (CDD 4.3 = V2.4.1)".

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
%% Preparing and compiling the modules (cached): cpm_asn1_prep.erl beside this
%% script, compiled and loaded when the oracle starts.

prepare(O) ->
    load_lib(cpm_asn1_prep),
    cpm_asn1_prep:prepare(O#{rules => [uper], script_dir => script_dir()}).

load_lib(Mod) ->
    Src = filename:join(script_dir(), atom_to_list(Mod) ++ ".erl"),
    case compile:file(Src, [binary, return_errors]) of
        {ok, Mod, Bin} ->
            {module, Mod} = code:load_binary(Mod, Src, Bin),
            ok;
        Err -> throw({fatal, "cannot compile ~ts: ~tp", [Src, Err]})
    end.

hex(Bin) -> [io_lib:format("~2.16.0b", [B]) || <<B>> <= Bin].
