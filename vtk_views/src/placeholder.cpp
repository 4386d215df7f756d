// Placeholder so the views library has a translation unit until its pipelines land.
namespace gaitscope::views {
int placeholder() { return 0; }
} // namespace gaitscope::views
