#include "app/errors.hpp"

#include <exception>
#include <new>
#include <system_error>

#include "app/commands.hpp"
#include "geometry/world.hpp"
#include "util/input_error.hpp"

namespace uavplan::app {

int report_current_exception(std::ostream& err) {
  try {
    throw;
  } catch (const util::InputError& e) {
    err << e.what() << '\n';
    return kExitBadInput;
  } catch (const geometry::OctomapFileError& e) {
    err << "uavplan: OctoMap " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::system_error& e) {
    err << "uavplan: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    err << "uavplan: out of memory\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    err << "uavplan: internal error: " << e.what() << '\n';
    return kExitInternal;
  } catch (...) {
    err << "uavplan: internal error: an unknown exception\n";
    return kExitInternal;
  }
}

}  // namespace uavplan::app
