%% cpm_json - a small JSON writer/reader for the terms Erlang/OTP's asn1 JER
%% back end (`asn1ct:compile(..., [jer])`) exchanges with its JSON library.
%%
%% OTP 25's generated JER code maps an ASN.1 value to a JSON term itself (X.697:
%% member names, ENUMERATED identifiers, hex strings, ...) and then calls
%% jsx:encode/1 and jsx:decode(Bin, [return_maps]) for the text. jsx is not part of
%% OTP (Debian: erlang-jsx); when it is not installed, install_jsx_shim/0 defines a
%% module `jsx` with those two functions on top of this writer/reader, so only the
%% JSON text layer is ours and the ASN.1-to-JSON mapping stays OTP's.
%%
%% Terms (jsx's conventions): a proplist [{Key, V}] or a map is an object ([{}] is
%% the empty object), any other list an array, a binary a string, true/false/null,
%% (the map #{value, length} of a BIT STRING is written in X.697's order, value first),
%% other atoms strings (OTP passes ENUMERATED identifiers as atoms), integers and
%% floats numbers. Keys: binaries or atoms. decode(Bin, Opts) returns objects as
%% maps with binary keys with return_maps in Opts (what OTP asks for), otherwise as
%% proplists in document order ([{}] when empty); strings as binaries, numbers as
%% integers or floats. decode/1 = decode(Bin, [return_maps]).
-module(cpm_json).
-export([encode/1, decode/1, decode/2, install_jsx_shim/0]).

install_jsx_shim() ->
    case code:which(jsx) of
        non_existing ->
            Src = "-module(jsx).\n-export([encode/1, encode/2, decode/1, decode/2]).\n"
                  "encode(T) -> cpm_json:encode(T).\nencode(T, _) -> cpm_json:encode(T).\n"
                  "decode(B) -> cpm_json:decode(B, []).\ndecode(B, O) -> cpm_json:decode(B, O).\n",
            Forms = forms(Src),
            {ok, jsx, Bin} = compile:forms(Forms, [binary]),
            {module, jsx} = code:load_binary(jsx, "cpm_json(jsx shim)", Bin),
            shim;
        _ -> jsx
    end.

forms(Src) ->
    {ok, Toks, _} = erl_scan:string(Src),
    split_forms(Toks, [], []).

split_forms([], [], Acc) -> lists:reverse(Acc);
split_forms([T = {dot, _} | Rest], Cur, Acc) ->
    {ok, F} = erl_parse:parse_form(lists:reverse([T | Cur])),
    split_forms(Rest, [], [F | Acc]);
split_forms([T | Rest], Cur, Acc) -> split_forms(Rest, [T | Cur], Acc).

%%---------------------------------------------------------------------------
%% Writer

encode(T) -> iolist_to_binary(enc(T)).

enc(true) -> <<"true">>;
enc(false) -> <<"false">>;
enc(null) -> <<"null">>;
enc(A) when is_atom(A) -> str(atom_to_binary(A, utf8));
enc(I) when is_integer(I) -> integer_to_binary(I);
enc(F) when is_float(F) -> float_to_binary(F, [short]);
enc(B) when is_binary(B) -> str(B);
enc(#{value := V, length := L} = M) when map_size(M) =:= 2 -> object([{value, V}, {length, L}]);
enc(M) when is_map(M) -> object(lists:sort(maps:to_list(M)));
enc([{}]) -> <<"{}">>;
enc(L = [{_, _} | _]) -> object(L);
enc(L) when is_list(L) -> [$[, lists:join($,, [enc(E) || E <- L]), $]].

object(KVs) ->
    [${, lists:join($,, [[key(K), $:, enc(V)] || {K, V} <- KVs]), $}].

key(K) when is_binary(K) -> str(K);
key(K) when is_atom(K) -> str(atom_to_binary(K, utf8));
key(K) when is_integer(K) -> str(integer_to_binary(K)).

str(B) -> [$", [esc(C) || <<C/utf8>> <= B], $"].

esc($") -> <<"\\\"">>;
esc($\\) -> <<"\\\\">>;
esc($\n) -> <<"\\n">>;
esc($\r) -> <<"\\r">>;
esc($\t) -> <<"\\t">>;
esc(C) when C < 16#20; C =:= 16#7f -> io_lib:format("\\u~4.16.0B", [C]);
esc(C) -> <<C/utf8>>.

%%---------------------------------------------------------------------------
%% Reader (RFC 8259; numbers with a fraction or exponent become floats)

decode(Bin) -> decode(Bin, [return_maps]).

decode(Bin, Opts) when is_binary(Bin) ->
    put(cpm_json_maps, lists:member(return_maps, Opts)),
    {V, Rest} = value(ws(Bin)),
    case ws(Rest) of
        <<>> -> V;
        _ -> error({json_trailing_data, byte_size(Rest)})
    end;
decode(L, Opts) when is_list(L) -> decode(iolist_to_binary(L), Opts).

ws(<<C, R/binary>>) when C =:= $\s; C =:= $\t; C =:= $\n; C =:= $\r -> ws(R);
ws(B) -> B.

value(<<"true", R/binary>>) -> {true, R};
value(<<"false", R/binary>>) -> {false, R};
value(<<"null", R/binary>>) -> {null, R};
value(<<$", R/binary>>) -> string(R, []);
value(<<${, R/binary>>) -> members(ws(R), []);
value(<<$[, R/binary>>) -> elements(ws(R), []);
value(B = <<C, _/binary>>) when C =:= $-; C >= $0, C =< $9 -> number(B);
value(B) -> error({json_syntax, binary:part(B, 0, min(20, byte_size(B)))}).

members(<<$}, R/binary>>, []) -> {json_object([]), R};
members(<<$", R0/binary>>, Acc) ->
    {K, R1} = string(R0, []),
    <<$:, R2/binary>> = ws(R1),
    {V, R3} = value(ws(R2)),
    case ws(R3) of
        <<$,, R4/binary>> -> members(ws(R4), [{K, V} | Acc]);
        <<$}, R4/binary>> -> {json_object(lists:reverse([{K, V} | Acc])), R4}
    end.

json_object(KVs) ->
    case get(cpm_json_maps) of
        true -> maps:from_list(KVs);
        _ when KVs =:= [] -> [{}];
        _ -> KVs
    end.

elements(<<$], R/binary>>, []) -> {[], R};
elements(B, Acc) ->
    {V, R1} = value(B),
    case ws(R1) of
        <<$,, R2/binary>> -> elements(ws(R2), [V | Acc]);
        <<$], R2/binary>> -> {lists:reverse([V | Acc]), R2}
    end.

string(<<$", R/binary>>, Acc) -> {unicode:characters_to_binary(lists:reverse(Acc)), R};
string(<<$\\, $u, H:4/binary, R/binary>>, Acc) ->
    C = binary_to_integer(H, 16),
    case {C >= 16#D800 andalso C =< 16#DBFF, R} of
        {true, <<$\\, $u, L:4/binary, R2/binary>>} ->
            Lo = binary_to_integer(L, 16),
            string(R2, [16#10000 + ((C - 16#D800) bsl 10) + (Lo - 16#DC00) | Acc]);
        _ -> string(R, [C | Acc])
    end;
string(<<$\\, E, R/binary>>, Acc) ->
    C = case E of
            $" -> $"; $\\ -> $\\; $/ -> $/; $b -> $\b; $f -> $\f;
            $n -> $\n; $r -> $\r; $t -> $\t
        end,
    string(R, [C | Acc]);
string(<<C/utf8, R/binary>>, Acc) -> string(R, [C | Acc]).

number(B) ->
    {match, [Num]} = re:run(B, "^-?(?:0|[1-9][0-9]*)(?:\\.[0-9]+)?(?:[eE][-+]?[0-9]+)?",
                            [{capture, first, binary}]),
    Rest = binary:part(B, byte_size(Num), byte_size(B) - byte_size(Num)),
    V = case re:run(Num, "[.eE]") of
            nomatch -> binary_to_integer(Num);
            _ ->
                %% Erlang's float parser wants a fraction: 1e5 -> 1.0e5
                N1 = case re:run(Num, "\\.") of
                         nomatch -> re:replace(Num, "([eE])", ".0\\1", [{return, binary}]);
                         _ -> Num
                     end,
                binary_to_float(N1)
        end,
    {V, Rest}.
