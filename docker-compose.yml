# dragfleet on PostgreSQL. `docker compose up --build`, then http://127.0.0.1:8080/readyz.
# The first admin (nothing is open until one exists), on the service's own database:
#   docker compose exec -T dragfleet dragfleet account create --name NAME --role admin --password-stdin <<< 'PASSWORD'
# Other host names than localhost / 127.0.0.1: set DRAGFLEET_ALLOWED_HOSTS below.
services:
  postgres:
    image: postgres:16
    environment:
      POSTGRES_USER: dragfleet
      POSTGRES_PASSWORD: dragfleet
      POSTGRES_DB: dragfleet
    volumes:
      - pgdata:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U dragfleet -d dragfleet"]
      interval: 5s
      timeout: 3s
      retries: 10

  dragfleet:
    build: .
    environment:
      DRAGFLEET_BIND: 0.0.0.0:8080
      DRAGFLEET_DATABASE_URL: postgres://dragfleet:dragfleet@postgres:5432/dragfleet
      RUST_LOG: info
    ports:
      - "127.0.0.1:8080:8080"
    depends_on:
      postgres:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "curl", "-fsS", "http://127.0.0.1:8080/readyz"]
      interval: 10s
      timeout: 3s
      retries: 3
      start_period: 5s
    restart: unless-stopped

volumes:
  pgdata:
