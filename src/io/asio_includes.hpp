// Boost.Asio headers used by the live sources. GCC 12 reports -Wnull-dereference inside
// Asio's scheduler after inlining (a false positive in a system header); silence only that.
#pragma once

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <boost/asio/serial_port.hpp>
#pragma GCC diagnostic pop
