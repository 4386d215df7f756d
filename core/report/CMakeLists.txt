# gaitscope_report: the report page (`gaitscope report`): one self-contained HTML file from
# check's result and JSON, the realism analysis and pictures rendered elsewhere (PNG bytes).
# io and below.
gaitscope_library(NAME report PUBLIC gaitscope_io)
