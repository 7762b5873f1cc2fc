# One image for the API, the workers and the migration step (docker-compose.yml picks the command).
FROM python:3.11-slim
RUN apt-get update && apt-get install -y --no-install-recommends libgl1 libglib2.0-0 && rm -rf /var/lib/apt/lists/*
WORKDIR /app
COPY pyproject.toml README.md ./
COPY wheelarch wheelarch
COPY workers workers
COPY backend backend
COPY migrations migrations
COPY sim sim
COPY bench bench
COPY detector detector
COPY frontend frontend
RUN pip install --no-cache-dir -e .
ENV WHEELARCH_DATA_DIR=/data OMP_NUM_THREADS=1
EXPOSE 8000
CMD ["wheelarch", "serve", "--host", "0.0.0.0", "--port", "8000"]
