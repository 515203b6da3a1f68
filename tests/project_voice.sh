#!/bin/sh
# The project speaks of itself: no word of how it was made (sessions, issues,
# questions asked of it) in its code, docs, study files or data. Exit 1 with
# every offending line, 0 when there is none. Recorded run summaries and the
# fuzzer's generated inputs are data written by programs, and are skipped.
root=${1:-.}
cd "$root" || exit 2
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  files=$(git ls-files)
else
  files=$(find . -type f ! -path './build*' ! -path './out/*' ! -path './.git/*' | sed 's|^\./||')
fi
hits=$(printf '%s\n' "$files" | grep -v -e '^reference_data/summaries/' -e '^tests/project_voice.sh$' \
  | tr '\n' '\0' | xargs -0 grep -n -i -E '\b(sessions?|issues?|questions?)\b' 2>/dev/null)
if [ -n "$hits" ]; then
  printf 'words of how the project was made (say what the project does instead):\n%s\n' "$hits"
  exit 1
fi
echo "no word of sessions, issues or questions"
