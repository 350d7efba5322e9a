// The extension module hamilton._hamilton; the package hamilton re-exports
// it (python/hamilton/__init__.py). docs/python.md is the guided tour.

#include <spdlog/spdlog.h>

#include "bindings.hpp"
#include "hamilton/logging.hpp"

PYBIND11_MODULE(_hamilton, m) {
  m.doc() =
      "libhamilton: multibody dynamics by the direct solution of Hamilton's law, from Python.";
  hamilton_python::bind_errors(m);
  hamilton_python::bind_values(m);
  hamilton_python::bind_model(m);
  hamilton_python::bind_simulation(m);
  hamilton_python::bind_trajectory(m);
  m.def(
      "set_log_level",
      [](const std::string& level) {
        const auto l = spdlog::level::from_str(level);
        if (l == spdlog::level::off && level != "off")
          throw pybind11::value_error("log level '" + level +
                                      "': trace, debug, info, warn, error, critical or off");
        hamilton::logger()->set_level(l);
      },
      pybind11::arg("level"), R"doc(
The level of the library's log (the spdlog logger "hamilton", to stderr):
trace, debug, info (default), warn, error, critical or off; as the command
line's --log-level.)doc");
}
