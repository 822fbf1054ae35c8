// A nodelet manager for the ThreadSanitizer run (scripts/tsan.sh), built with -fsanitize=thread.
//
// Debian's /usr/lib/nodelet/nodelet exports its own, uninstrumented copy of boost's shared_ptr reference
// counting (sp_counted_base::release), and the dynamic linker lets every library use it, so TSan never saw a
// message's count drop: each last release of a message read on another thread looked like a race. This
// manager exports an instrumented copy instead (linked with --export-dynamic), which the libraries then use.
#include <nodelet/loader.h>
#include <ros/ros.h>
#include <boost/smart_ptr/detail/sp_counted_base.hpp>

// Referenced out of line, so the instrumented definitions are emitted here and exported.
void (boost::detail::sp_counted_base::*volatile const kExportRelease)() = &boost::detail::sp_counted_base::release;
void (boost::detail::sp_counted_base::*volatile const kExportWeakRelease)() =
    &boost::detail::sp_counted_base::weak_release;
void (boost::detail::sp_counted_base::*volatile const kExportDestroy)() = &boost::detail::sp_counted_base::destroy;

int main(int argc, char** argv)
{
  ros::init(argc, argv, "manager");
  nodelet::Loader loader;  // the load/unload/list services and the worker threads, as `nodelet manager`
  ros::spin();
  return 0;
}
