require "os"
require "../../etc/passwd"
