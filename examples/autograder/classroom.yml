# GitHub Classroom / CI: grade the student's repository on every push and publish the JUnit XML.
# Put this at .github/workflows/grade.yml of the assignment's template, the rubric at .github/rubric.toml.
name: grade
on: [push, workflow_dispatch]
jobs:
  grade:
    runs-on: ubuntu-latest
    timeout-minutes: 10
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.12"
      - name: Mesa's EGL and llvmpipe (OpenGL without a GPU)
        run: sudo apt-get update && sudo apt-get install -y --no-install-recommends libegl1 libgl1-mesa-dri
      - name: shaderdbg (the course's copy)
        run: pip install "shaderdbg @ git+https://github.com/COURSE/shaderdbg"
      - name: grade
        run: shaderdbg grade . --rubric .github/rubric.toml --junit-xml grade.xml --csv grade.csv
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: grade
          path: |
            grade.xml
            grade.csv
