/* hello_status SOCKET: for crates/wire/tests/peer_uid.rs. Connects to a softgl serve Unix
 * socket, sends a client hello of protocol version 1 without authentication (docs/WIRE.md,
 * "Handshake") and prints the status byte of the server's hello. Exit status 3 when the
 * connection cannot be made (e.g. the socket file's mode forbids it), 4 on a short answer. */
#include <stdio.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

int main(int argc, char **argv) {
    if (argc != 2)
        return 2;
    int fd = socket(AF_UNIX, SOCK_STREAM, 0);
    struct sockaddr_un a = {0};
    a.sun_family = AF_UNIX;
    strncpy(a.sun_path, argv[1], sizeof a.sun_path - 1);
    if (fd < 0 || connect(fd, (struct sockaddr *)&a, sizeof a) != 0) {
        perror("connect");
        return 3;
    }
    unsigned char hello[21] = {'S', 'O', 'F', 'T', 'G', 'L', 'W', 0, 1, 0};
    if (write(fd, hello, sizeof hello) != (ssize_t)sizeof hello)
        return 4;
    unsigned char answer[19];
    size_t got = 0;
    while (got < sizeof answer) {
        ssize_t n = read(fd, answer + got, sizeof answer - got);
        if (n <= 0)
            return 4;
        got += (size_t)n;
    }
    printf("%d\n", answer[18]);
    return 0;
}
