#!/usr/bin/env bash
# tests/cli/every_option.sh BTFX SCRATCH GROUP [INPUTS...]: runs every choice of a subcommand's
# enumerated options on tiny inputs (each alone, and the bench's methods in pairs), so that an option
# combination that --help offers cannot crash unseen (the CI build has ASan and UBSan, which abort).
# Fails on the first run that does not exit 0, printing its command line and output.
set -uo pipefail
btfx=$1 scratch=$2 group=$3
shift 3
mkdir -p "$scratch"
runs=0
run() {
  runs=$((runs + 1))
  if ! out=$("$btfx" "$@" 2>&1); then
    echo "FAILED: btfx $*"
    echo "$out" | tail -20
    exit 1
  fi
}
case $group in
bench-compress-alone | bench-compress-pairs)
  methods=(svd svd+dc tpe3 tpe3-plain tpe4 tpe4-plain tpe3-f64 tpe4-f64 tpe3+refine tpe4+refine tpe3+colour
    tpe3+lumchroma tpe3+weighted tpe4+weighted tucker)
  tiny=(bench compress --grid small --polygons 1 --plain-polygons 1 --threads 1)
  if [ "$group" = bench-compress-alone ]; then
    for m in "${methods[@]}"; do run "${tiny[@]}" --methods "$m"; done
  else
    for ((i = 0; i < ${#methods[@]}; ++i)); do
      for ((j = i + 1; j < ${#methods[@]}; ++j)); do run "${tiny[@]}" --methods "${methods[i]},${methods[j]}"; done
    done
  fi
  ;;
compress) # INPUTS: a raw database
  db=$1
  for m in svd tpe3 tpe4 tucker best; do
    for c in rgb lumchroma; do run compress "$db" -o "$scratch/m.btfm" --method "$m" --colour "$c" --max-terms 8; done
    run compress "$db" -o "$scratch/m.btfm" --method "$m" --missing weighted --max-terms 8
    run compress "$db" -o "$scratch/m.btfm" --method "$m" --refine --max-terms 8
    run compress "$db" -o "$scratch/m.btfm" --method "$m" --dc factored --max-terms 8
    run compress "$db" -o "$scratch/m.btfm" --method "$m" --bits auto --max-terms 8
  done
  run inspect "$scratch/m.btfm"
  run compress "$db" -o "$scratch/m.btfm" --method best --colour lumchroma --dc factored --bits auto --zstd --max-terms 8
  run inspect "$scratch/m.btfm"
  run compress "$db" -o "$scratch/m.btfm" --double-search --max-terms 8
  run inspect "$scratch/m.btfm"
  ;;
render) # INPUTS: a scene, its model, its raw database
  scene=$1 model=$2 db=$3
  for p in decode factored; do
    for flags in "" --no-alpha --transparent "--no-alpha --transparent"; do
      # shellcheck disable=SC2086
      run render "$scene" --model "$model" --path "$p" $flags -o "$scratch/r.png" --validate
    done
  done
  for flags in "" --no-alpha --transparent; do
    # shellcheck disable=SC2086
    run render "$scene" --database "$db" $flags -o "$scratch/r.png" --validate
  done
  for paths in decode factored decode,factored; do
    run bench render "$model" --paths "$paths" --size 64 48 --frames 2 --warmup 0 --terms 1 --validate
  done
  for format in png exr; do
    run render "$scene" --model "$model" --frames 2 --format "$format" -o "$scratch/frames-$format" --validate
  done
  run render "$scene" --model "$model" --time 0.5 --camera camera -o "$scratch/r.png" --validate
  ;;
synth)
  for object in postbox can bear; do
    for rig in small default; do run synth "$object" -o "$scratch/$object-$rig" --rig "$rig" --size 24 24 --triangles 500 --truth-views 1 --scan; done
  done
  ;;
*)
  echo "every_option.sh: unknown group $group" >&2
  exit 2
  ;;
esac
echo "every_option.sh: $group: $runs runs, all exit 0"
